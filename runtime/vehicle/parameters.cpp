#include "runtime/vehicle/parameters.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "hisnet_runtime_generated/parameters_json.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"

namespace hisnet::runtime {
namespace {

using Field = double VehicleParameters::*;

// The struct fields, by the names used in specs/parameters.json.
constexpr std::array<std::pair<std::string_view, Field>, 19> kFields{{
    {"m_s", &VehicleParameters::m_s},   {"I_r", &VehicleParameters::I_r},
    {"m_uL", &VehicleParameters::m_uL}, {"m_uR", &VehicleParameters::m_uR},
    {"l_L", &VehicleParameters::l_L},   {"l_R", &VehicleParameters::l_R},
    {"k_L", &VehicleParameters::k_L},   {"k_R", &VehicleParameters::k_R},
    {"k_tL", &VehicleParameters::k_tL}, {"k_tR", &VehicleParameters::k_tR},
    {"c_tL", &VehicleParameters::c_tL}, {"c_tR", &VehicleParameters::c_tR},
    {"h_r", &VehicleParameters::h_r},   {"D_b", &VehicleParameters::D_b},
    {"D_r", &VehicleParameters::D_r},   {"R_u", &VehicleParameters::R_u},
    {"R_l", &VehicleParameters::R_l},   {"R_a", &VehicleParameters::R_a},
    {"C_A", &VehicleParameters::C_A},
}};

std::vector<ParameterSpec> parse_specs() {
  const auto document = nlohmann::json::parse(detail::kParametersJson);
  std::vector<ParameterSpec> specs;
  for (const auto& entry : document.at("parameters")) {
    ParameterSpec spec{entry.at("name").get<std::string>(),
                       entry.at("unit").get<std::string>(),
                       entry.value("description", std::string()),
                       entry.at("default").get<double>(),
                       entry.at("min").get<double>(),
                       entry.at("max").get<double>()};
    if (!in_interval(spec.default_value, {spec.min, spec.max})) {
      throw std::logic_error("specs/parameters.json: default of " + spec.name +
                             " is outside its own range");
    }
    specs.push_back(std::move(spec));
  }
  // The JSON and the struct must name the same parameters (a build-time inconsistency otherwise).
  if (specs.size() != kFields.size()) {
    throw std::logic_error("specs/parameters.json lists " + std::to_string(specs.size()) +
                           " parameters but VehicleParameters has " +
                           std::to_string(kFields.size()));
  }
  for (const auto& spec : specs) {
    bool found = false;
    for (const auto& field : kFields) found = found || field.first == spec.name;
    if (!found) {
      throw std::logic_error("specs/parameters.json names '" + spec.name +
                             "', which VehicleParameters does not have");
    }
  }
  return specs;
}

std::string allowed_names() {
  std::string text;
  for (const auto& spec : parameter_specs()) text += (text.empty() ? "" : ", ") + spec.name;
  return text;
}

Field field_of(std::string_view name) {
  for (const auto& field : kFields) {
    if (field.first == name) return field.second;
  }
  throw ParameterError("unknown parameter '" + std::string(name) +
                       "'; allowed: " + allowed_names());
}

void check_range(const ParameterSpec& spec, double value, std::string_view prefix) {
  if (!in_interval(value, {spec.min, spec.max})) {
    throw ParameterError(std::string(prefix) + out_of_range_message("parameter " + spec.name, value,
                                                                    {spec.min, spec.max},
                                                                    spec.unit));
  }
}

}  // namespace

const std::vector<ParameterSpec>& parameter_specs() {
  static const std::vector<ParameterSpec> specs = parse_specs();
  return specs;
}

VehicleParameters::VehicleParameters() {
  for (const auto& field : kFields) this->*field.second = std::numeric_limits<double>::quiet_NaN();
}

VehicleParameters VehicleParameters::defaults() {
  VehicleParameters p;
  for (const auto& spec : parameter_specs()) p.*field_of(spec.name) = spec.default_value;
  return p;
}

VehicleParameters VehicleParameters::from_json(const nlohmann::json& overrides,
                                               std::string_view source_name) {
  VehicleParameters p = defaults();
  p.apply_json(overrides, source_name);
  return p;
}

void VehicleParameters::apply_json(const nlohmann::json& overrides, std::string_view source_name) {
  const std::string prefix = std::string(source_name) + ": ";
  if (!overrides.is_object()) {
    throw ParameterError(prefix + "expected a JSON object mapping parameter names to numbers");
  }
  for (const auto& [key, value] : overrides.items()) {
    if (key == "comment" && value.is_string()) continue;
    const ParameterSpec* found = nullptr;
    for (const auto& s : parameter_specs()) found = s.name == key ? &s : found;
    if (found == nullptr) {
      throw ParameterError(prefix + "unknown parameter '" + key + "'; allowed: " + allowed_names());
    }
    if (!value.is_number()) {
      throw ParameterError(prefix + "parameter " + key + " must be a number, got " +
                           std::string(value.type_name()));
    }
    const double v = value.get<double>();
    check_range(*found, v, prefix);
    this->*field_of(key) = v;
  }
  try {
    validate();
  } catch (const ParameterError& e) {
    throw ParameterError(prefix + e.what());
  }
}

void VehicleParameters::set(std::string_view name, double value) {
  const Field field = field_of(name);
  check_range(spec(name), value, "");
  this->*field = value;
}

double VehicleParameters::get(std::string_view name) const { return this->*field_of(name); }

namespace {
// Each spec with its struct field, looked up once (validate() runs in the optimiser's loop).
const std::vector<std::pair<const ParameterSpec*, Field>>& spec_fields() {
  static const auto table = [] {
    std::vector<std::pair<const ParameterSpec*, Field>> out;
    for (const auto& s : parameter_specs()) out.emplace_back(&s, field_of(s.name));
    return out;
  }();
  return table;
}
}  // namespace

void VehicleParameters::validate() const {
  for (const auto& [s, field] : spec_fields()) check_range(*s, this->*field, "");
  if (!(D_r < D_b)) {
    throw ParameterError("parameter D_r = " + format_number(D_r) + " must be below D_b = " +
                         format_number(D_b) + " (m): the rod must fit in the bore");
  }
}

nlohmann::json VehicleParameters::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& s : parameter_specs()) out[s.name] = this->*field_of(s.name);
  return out;
}

std::vector<std::string> VehicleParameters::names() {
  std::vector<std::string> out;
  for (const auto& s : parameter_specs()) out.push_back(s.name);
  return out;
}

const ParameterSpec& VehicleParameters::spec(std::string_view name) {
  for (const auto& s : parameter_specs()) {
    if (s.name == name) return s;
  }
  throw ParameterError("unknown parameter '" + std::string(name) +
                       "'; allowed: " + allowed_names());
}

const std::string& VehicleParameters::unit(std::string_view name) { return spec(name).unit; }

const std::string& VehicleParameters::description(std::string_view name) {
  return spec(name).description;
}

double VehicleParameters::lower_area() const { return std::numbers::pi * D_b * D_b / 4.0; }

double VehicleParameters::upper_area() const {
  return std::numbers::pi * (D_b * D_b - D_r * D_r) / 4.0;
}

}  // namespace hisnet::runtime
