#include "study/candidate_result.h"

#include <cmath>
#include <limits>

#include "network/element.h"
#include "runtime/errors.h"
#include "study/design_options.h"

namespace hisnet::study {

using runtime::ModelError;
using runtime::OptionError;

namespace {

// JSON has no infinity: non-finite numbers are written as null and read back as +inf.
nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
double read_number(const nlohmann::json& j, const char* key) {
  const auto& v = j.at(key);
  return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
}

}  // namespace

bool usable_status(const std::string& s) {
  return s == "converged" || s == "budget_exhausted" || s == "time_limit" ||
         s == "roundoff_limited" || s == "evaluated" || s == "family_optimum";
}

double improvement_pct(double J_ref, double J) {
  if (!(std::isfinite(J_ref) && J_ref > 0 && std::isfinite(J))) return 0.0;
  return 100.0 * (J_ref - J) / J_ref;
}

double roll_mode_area(const runtime::VehicleParameters& v) {
  return v.upper_area() + v.lower_area();
}

std::map<std::string, double> mechanical_equivalents(const runtime::VehicleParameters& vehicle,
                                                     const std::map<std::string, double>& values) {
  const double A = roll_mode_area(vehicle), A2 = A * A;
  std::map<std::string, double> out;
  for (const auto& [name, v] : values) {
    if (name != "C_A" && !is_valid_element_name(name)) continue;
    // Each element as the mechanical element of the roll mode (docs/MODEL.md §3.6).
    out[name] = parameter_kind(name) == ParameterKind::kResistance ||
                        parameter_kind(name) == ParameterKind::kInertance
                    ? A2 * v
                    : A2 / v;
  }
  return out;
}

nlohmann::ordered_json CandidateResult::to_json() const {
  nlohmann::ordered_json j;
  j["format"] = kDesignResultFormat;
  j["id"] = id;
  j["expr"] = expr;
  j["role"] = role;
  if (!family.empty()) j["family"] = family;
  j["J"] = finite_or_null(J);
  j["peak_roll_deg"] = finite_or_null(peak_roll_deg);
  j["feasible"] = feasible;
  j["constraint_margin_deg"] = finite_or_null(constraint_margin_deg);
  j["constraint_margin_pct"] = finite_or_null(constraint_margin_pct);
  j["improvement_vs_benchmark_pct"] = improvement_vs_benchmark_pct;
  j["improvement_vs_optimised_benchmark_pct"] = improvement_vs_optimised_benchmark_pct;
  j["parameters"] = parameters;
  nlohmann::ordered_json vals = nlohmann::ordered_json::object();
  nlohmann::ordered_json mech = nlohmann::ordered_json::object();
  nlohmann::ordered_json bound = nlohmann::ordered_json::object();
  for (const auto& p : parameters) {
    if (auto it = values.find(p); it != values.end()) vals[p] = finite_or_null(it->second);
    if (auto it = mechanical.find(p); it != mechanical.end()) mech[p] = finite_or_null(it->second);
    if (auto it = on_bound.find(p); it != on_bound.end()) bound[p] = it->second;
  }
  j["values"] = vals;
  j["mechanical"] = mech;
  j["on_bound"] = bound;
  j["evaluations"] = evaluations;
  j["certified"] = certified;
  j["spread_pct"] = finite_or_null(spread_pct);
  j["starts"] = starts;
  {
    nlohmann::ordered_json sets = nlohmann::ordered_json::array();
    for (double v : start_set_J) sets.push_back(finite_or_null(v));
    j["start_set_J"] = sets;
  }
  j["warm_set"] = warm_set;
  j["limits"] = limits;
  j["reduces_to"] = reduces_to;
  j["at_limit"] = at_limit;
  j["family_optimum"] = family_optimum;
  j["status"] = status;
  j["message"] = message;
  j["seconds"] = seconds;
  j["seed"] = seed;
  j["config_hash"] = config_hash;
  return j;
}

CandidateResult CandidateResult::from_json(const nlohmann::json& j) {
  if (j.at("format").get<std::string>() != kDesignResultFormat) {
    throw OptionError("unknown result format '" + j.at("format").get<std::string>() + "'");
  }
  CandidateResult r;
  r.id = j.at("id").get<std::string>();
  r.expr = j.at("expr").get<std::string>();
  r.role = j.at("role").get<std::string>();
  r.family = j.value("family", std::string());
  r.J = read_number(j, "J");
  r.peak_roll_deg = read_number(j, "peak_roll_deg");
  r.feasible = j.at("feasible").get<bool>();
  r.constraint_margin_deg = read_number(j, "constraint_margin_deg");
  r.constraint_margin_pct = read_number(j, "constraint_margin_pct");
  r.parameters = j.at("parameters").get<std::vector<std::string>>();
  for (const auto& [k, v] : j.at("values").items()) {
    r.values[k] = v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
  }
  for (const auto& [k, v] : j.at("mechanical").items()) {
    r.mechanical[k] = v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
  }
  r.on_bound = j.at("on_bound").get<std::map<std::string, std::string>>();
  r.evaluations = j.at("evaluations").get<int>();
  r.certified = j.at("certified").get<bool>();
  r.spread_pct = read_number(j, "spread_pct");
  r.starts = j.at("starts").get<int>();
  for (const auto& v : j.at("start_set_J")) {
    r.start_set_J.push_back(v.is_null() ? std::numeric_limits<double>::infinity()
                                        : v.get<double>());
  }
  r.warm_set = j.at("warm_set").get<bool>();
  r.limits = j.at("limits").get<std::vector<std::string>>();
  r.reduces_to = j.at("reduces_to").get<std::string>();
  r.at_limit = j.at("at_limit").get<bool>();
  r.family_optimum = j.at("family_optimum").get<bool>();
  r.status = j.at("status").get<std::string>();
  r.message = j.at("message").get<std::string>();
  r.seconds = j.at("seconds").get<double>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.config_hash = j.at("config_hash").get<std::string>();
  return r;
}

std::vector<double> bound_values(const runtime::NetworkModel& model, const CandidateResult& r) {
  std::vector<double> out;
  for (const auto& p : model.parameters()) {
    auto it = r.values.find(p);
    if (it == r.values.end()) {
      throw ModelError("result of " + r.id + " has no value for parameter " + p);
    }
    out.push_back(it->second);
  }
  return out;
}

}  // namespace hisnet::study
