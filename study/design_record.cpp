#include "study/design_record.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/errors.h"

namespace hisnet::study {

using runtime::OptionError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const nlohmann::json& field(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) throw OptionError("design record: not a JSON object");
  const auto it = j.find(key);
  if (it == j.end()) throw OptionError(std::string("design record: no key '") + key + "'");
  return *it;
}

[[noreturn]] void wrong_type(const char* key, const char* expected) {
  throw OptionError(std::string("design record: '") + key + "' is not " + expected);
}

double number_or_null(const nlohmann::json& v, const char* key) {
  if (v.is_null()) return kInf;
  if (!v.is_number()) wrong_type(key, "a number or null");
  return v.get<double>();
}

std::string text(const nlohmann::json& j, const char* key) {
  const auto& v = field(j, key);
  if (!v.is_string()) wrong_type(key, "a string");
  return v.get<std::string>();
}

template <class T>
T integer(const nlohmann::json& j, const char* key) {
  const auto& v = field(j, key);
  if (!v.is_number_integer()) wrong_type(key, "an integer");
  if constexpr (std::is_unsigned_v<T>) {
    if (!v.is_number_unsigned()) wrong_type(key, "a non-negative integer");
  }
  return v.get<T>();
}

template <class T>
std::map<std::string, T> object_of(const nlohmann::json& j, const char* key) {
  const auto& v = field(j, key);
  if (!v.is_object()) wrong_type(key, "an object");
  std::map<std::string, T> out;
  for (const auto& [name, x] : v.items()) {
    if constexpr (std::is_same_v<T, double>) {
      out[name] = number_or_null(x, key);
    } else {
      if (!x.is_string()) wrong_type(key, "an object of strings");
      out[name] = x.template get<std::string>();
    }
  }
  return out;
}

}  // namespace

nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json DesignRecord::to_json() const {
  nlohmann::ordered_json j;
  j["id"] = id;
  j["role"] = role;
  j["network"] = network;
  j["J"] = finite_or_null(J);
  j["peak_roll_deg"] = finite_or_null(peak_roll_deg);
  j["feasible"] = feasible;
  j["improvement_vs_benchmark_pct"] = improvement_vs_benchmark_pct;
  j["improvement_vs_optimised_benchmark_pct"] = improvement_vs_optimised_benchmark_pct;
  j["parameters"] = parameters;
  // Written in model order (parameters), not the maps' name order.
  nlohmann::ordered_json vals = nlohmann::ordered_json::object();
  nlohmann::ordered_json unit = nlohmann::ordered_json::object();
  nlohmann::ordered_json bound = nlohmann::ordered_json::object();
  for (const auto& p : parameters) {
    if (auto it = values.find(p); it != values.end()) vals[p] = finite_or_null(it->second);
    if (auto it = units.find(p); it != units.end()) unit[p] = it->second;
    if (auto it = on_bound.find(p); it != on_bound.end()) bound[p] = it->second;
  }
  j["values"] = std::move(vals);
  j["units"] = std::move(unit);
  j["on_bound"] = std::move(bound);
  j["status"] = status;
  j["message"] = message;
  j["evaluations"] = evaluations;
  j["seconds"] = seconds;
  j["seed"] = seed;
  j["config_hash"] = config_hash;
  return j;
}

DesignRecord DesignRecord::from_json(const nlohmann::json& j) {
  DesignRecord r;
  r.id = text(j, "id");
  r.role = text(j, "role");
  r.network = text(j, "network");
  r.J = number_or_null(field(j, "J"), "J");
  r.peak_roll_deg = number_or_null(field(j, "peak_roll_deg"), "peak_roll_deg");
  if (!field(j, "feasible").is_boolean()) wrong_type("feasible", "true or false");
  r.feasible = j.at("feasible").get<bool>();
  for (const char* key : {"improvement_vs_benchmark_pct", "improvement_vs_optimised_benchmark_pct"})
    if (!field(j, key).is_number()) wrong_type(key, "a number");
  r.improvement_vs_benchmark_pct = j.at("improvement_vs_benchmark_pct").get<double>();
  r.improvement_vs_optimised_benchmark_pct =
      j.at("improvement_vs_optimised_benchmark_pct").get<double>();
  const auto& names = field(j, "parameters");
  if (!names.is_array()) wrong_type("parameters", "an array of names");
  for (const auto& n : names) {
    if (!n.is_string()) wrong_type("parameters", "an array of names");
    r.parameters.push_back(n.get<std::string>());
  }
  r.values = object_of<double>(j, "values");
  r.units = object_of<std::string>(j, "units");
  r.on_bound = object_of<std::string>(j, "on_bound");
  for (const auto& [name, v] : r.values) {
    (void)v;
    if (std::find(r.parameters.begin(), r.parameters.end(), name) == r.parameters.end())
      throw OptionError("design record: value '" + name + "' is not one of its parameters");
  }
  r.status = text(j, "status");
  r.message = text(j, "message");
  r.evaluations = integer<int>(j, "evaluations");
  if (!field(j, "seconds").is_number()) wrong_type("seconds", "a number");
  r.seconds = j.at("seconds").get<double>();
  r.seed = integer<std::uint64_t>(j, "seed");
  r.config_hash = text(j, "config_hash");
  return r;
}

}  // namespace hisnet::study
