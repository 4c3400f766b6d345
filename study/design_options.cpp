#include "study/design_options.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "network/element.h"
#include "runtime/errors.h"
#include "runtime/optimization/certified_search.h"
#include "runtime/optimization/optimizer_presets.h"

namespace hisnet::study {

using optimization::CertifiedSearchOptions;
using optimization::OptimizerOptions;
using runtime::OptionError;

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void check_bounds(const std::string& name, const ValueBounds& b) {
  if (!(std::isfinite(b.lower) && std::isfinite(b.upper) && b.lower > 0 && b.upper > b.lower)) {
    throw OptionError("bounds of " + name + " = [" + number(b.lower) + ", " + number(b.upper) +
                      "] are invalid; they must satisfy 0 < lower < upper < inf");
  }
}

nlohmann::ordered_json bounds_json(const ValueBounds& b) { return {b.lower, b.upper}; }

}  // namespace

OptimizerOptions design_optimizer_defaults() { return optimization::presets::design_start_set(); }

int default_set_evaluations(std::size_t n) { return 500 + 500 * static_cast<int>(n); }

// ----- parameter kinds and bounds --------------------------------------------------------

bool is_parameter_name(const std::string& name) {
  return name == "C_A" || is_valid_element_name(name.substr(0, name.find('@')));
}

ParameterKind parameter_kind(const std::string& full_name) {
  if (full_name == "C_A") return ParameterKind::kAccumulator;
  // A value of its own at a site (R1@R_Au, enumeration/placement.h) has the kind of its element.
  const std::string name = full_name.substr(0, full_name.find('@'));
  if (!is_valid_element_name(name)) {
    throw OptionError("parameter '" + full_name +
                      "' has no kind: element names start with R, I or C, or it is C_A");
  }
  switch (kind_of_element_name(name)) {
    case ElementKind::Resistance:
      return ParameterKind::kResistance;
    case ElementKind::Inertance:
      return ParameterKind::kInertance;
    case ElementKind::Compliance:
      return ParameterKind::kCompliance;
  }
  return ParameterKind::kCompliance;  // unreachable
}

const char* parameter_unit(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::kResistance:
      return "Pa s/m^3";
    case ParameterKind::kInertance:
      return "kg/m^4";
    case ParameterKind::kCompliance:
    case ParameterKind::kAccumulator:
      return "m^3/Pa";
  }
  return "";
}

std::string parameter_unit(const std::string& name) {
  if (!is_parameter_name(name)) return "";
  return parameter_unit(parameter_kind(name));
}

ValueBounds DesignBounds::for_parameter(const std::string& name) const {
  if (auto it = overrides.find(name); it != overrides.end()) return it->second;
  switch (parameter_kind(name)) {
    case ParameterKind::kResistance:
      return R;
    case ParameterKind::kInertance:
      return I;
    case ParameterKind::kCompliance:
      return C;
    case ParameterKind::kAccumulator:
      return C_A;
  }
  return C;  // unreachable
}

void DesignBounds::set(const std::string& name, ValueBounds bounds) {
  check_bounds(name, bounds);
  if (name == "R") {
    R = bounds;
  } else if (name == "I") {
    I = bounds;
  } else if (name == "C") {
    C = bounds;
  } else if (name == "C_A") {
    C_A = bounds;
  } else {
    if (!is_parameter_name(name)) {
      throw OptionError("bounds for '" + name +
                        "': not a parameter name (R, I, C, C_A, or an element name such as R1)");
    }
    overrides[name] = bounds;
  }
}

void DesignBounds::validate() const {
  check_bounds("R", R);
  check_bounds("I", I);
  check_bounds("C", C);
  check_bounds("C_A", C_A);
  for (const auto& [name, b] : overrides) check_bounds(name, b);
}

nlohmann::ordered_json DesignBounds::to_json() const {
  nlohmann::ordered_json by_name = nlohmann::ordered_json::object();
  for (const auto& [name, b] : overrides) by_name[name] = bounds_json(b);
  return {{"R", bounds_json(R)},
          {"I", bounds_json(I)},
          {"C", bounds_json(C)},
          {"C_A", bounds_json(C_A)},
          {"overrides", by_name}};
}

namespace {

// The certificate's settings are DesignOptions fields under the certificate's names
// (certified_search.h); its errors are re-named to the fields they came from.
void validate_certificate(const CertifiedSearchOptions& c) {
  try {
    c.validate();
  } catch (const OptionError& e) {
    const std::string& n = e.name();
    const char* field = n == "start sets"                  ? "start_sets"
                        : n == "certificate tolerance"     ? "tolerance"
                        : n == "max sets"                  ? "max_sets"
                        : n == "evaluations per start set" ? "set_evaluations"
                        : n == "evaluation cap (budget)"   ? "budget"
                                                           : nullptr;
    if (field == nullptr) throw;
    throw OptionError(field, e.detail());
  }
}

}  // namespace

void DesignOptions::validate() const {
  cost.validate();
  bounds.validate();
  if (budget < 10 || budget > 100000000) {
    throw OptionError(
        "budget", std::to_string(budget) + " evaluations per candidate is out of range [10, 1e8]");
  }
  if (set_evaluations != 0 && (set_evaluations < 10 || set_evaluations > budget)) {
    throw OptionError("set_evaluations", std::to_string(set_evaluations) +
                                             " is out of range: 0 (automatic) or [10, budget = " +
                                             std::to_string(budget) + "]");
  }
  if (gradient_polish < 0 || gradient_polish > 10000) {
    throw OptionError(
        "gradient_polish",
        std::to_string(gradient_polish) + " evaluations is out of range [0, 10000] (0: no polish)");
  }
  CertifiedSearchOptions c;
  c.start_sets = start_sets;
  c.tolerance = tolerance;
  c.max_sets = max_sets;
  c.set_evaluations = std::min(budget, set_evaluations > 0 ? set_evaluations : 10);
  c.max_evaluations = budget;
  c.set = optimizer;
  validate_certificate(c);
  if (!(max_pole_magnitude > 0)) {
    throw OptionError("max_pole_magnitude",
                      number(max_pole_magnitude) + " rad/s is out of range (> 0)");
  }
  if (threads < 0 || threads > 1024) {
    throw OptionError("threads",
                      std::to_string(threads) + " is out of range [0, 1024] (0 = every core)");
  }
  OptimizerOptions o = optimizer;
  o.max_evaluations = budget;
  o.validate();
  if (full_car) {
    full_car->validate();
    optimization::check_full_car_cost_options(cost);
  }
}

nlohmann::ordered_json DesignOptions::to_json() const {
  nlohmann::ordered_json j = {
      {"cost", cost.to_json()},
      {"bounds", bounds.to_json()},
      {"bound_benchmark", bound_benchmark},
      {"budget", budget},
      {"start_sets", start_sets},
      {"tolerance", tolerance},
      {"max_sets", max_sets},
      {"set_evaluations", set_evaluations},
      {"gradient_polish", gradient_polish},
      {"seed", seed},
      {"threads", threads},
      {"max_pole_magnitude", std::isfinite(max_pole_magnitude)
                                 ? nlohmann::ordered_json(max_pole_magnitude)
                                 : nlohmann::ordered_json(nullptr)},
      {"optimizer", optimizer.to_json()}};
  if (!host_netlist.empty()) j["host_netlist"] = host_netlist;
  if (full_car) j["full_car"] = full_car->to_json();
  return j;
}

}  // namespace hisnet::study
