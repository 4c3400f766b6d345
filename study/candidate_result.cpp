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
    if (!is_parameter_name(name)) continue;
    // Each element as the mechanical element of the roll mode (docs/MODEL.md §3.6).
    out[name] = parameter_kind(name) == ParameterKind::kResistance ||
                        parameter_kind(name) == ParameterKind::kInertance
                    ? A2 * v
                    : A2 / v;
  }
  return out;
}

std::map<std::string, double> mechanical_equivalents(const runtime::VehicleParameters& vehicle,
                                                     const std::map<std::string, double>& values,
                                                     const runtime::NetworkModel& model) {
  std::map<std::string, double> out = mechanical_equivalents(vehicle, values);
  if (model.is_port_model()) std::erase_if(out, [](const auto& e) { return e.first != "C_A"; });
  return out;
}

nlohmann::ordered_json CandidateResult::to_json() const {
  DesignRecord core = *this;
  for (const auto& p : parameters)
    if (is_parameter_name(p)) core.units[p] = parameter_unit(p);
  nlohmann::ordered_json j;
  j["format"] = kDesignResultFormat;
  j.update(core.to_json());
  if (!family.empty()) j["family"] = family;
  j["constraint_margin_deg"] = finite_or_null(constraint_margin_deg);
  j["constraint_margin_pct"] = finite_or_null(constraint_margin_pct);
  nlohmann::ordered_json mech = nlohmann::ordered_json::object();
  for (const auto& p : parameters)
    if (auto it = mechanical.find(p); it != mechanical.end()) mech[p] = finite_or_null(it->second);
  j["mechanical"] = mech;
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
  if (cpu_seconds >= 0) j["cpu_seconds"] = cpu_seconds;
  if (full_car) {
    j["full_car"] = {{"peak_pitch_deg", finite_or_null(full_car->peak_pitch_deg)},
                     {"warp_stiffness_N_per_m", finite_or_null(full_car->warp)}};
  }
  return j;
}

CandidateResult CandidateResult::from_json(const nlohmann::json& j) {
  if (j.at("format").get<std::string>() != kDesignResultFormat) {
    throw OptionError("unknown result format '" + j.at("format").get<std::string>() + "'");
  }
  CandidateResult r;
  static_cast<DesignRecord&>(r) = DesignRecord::from_json(j);
  r.family = j.value("family", std::string());
  r.constraint_margin_deg = read_number(j, "constraint_margin_deg");
  r.constraint_margin_pct = read_number(j, "constraint_margin_pct");
  for (const auto& [k, v] : j.at("mechanical").items()) {
    r.mechanical[k] = v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
  }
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
  if (auto it = j.find("cpu_seconds"); it != j.end()) {
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0) {
      throw OptionError("design result: 'cpu_seconds' must be a finite number >= 0");
    }
    r.cpu_seconds = it->get<double>();
  }
  if (auto it = j.find("full_car"); it != j.end()) {
    r.full_car = FullCarFigures{read_number(*it, "peak_pitch_deg"),
                                read_number(*it, "warp_stiffness_N_per_m")};
  }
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
