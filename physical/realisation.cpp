#include "physical/realisation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "physical/components/accumulator.h"
#include "physical/components/dual_spring_device.h"
#include "physical/components/orifice.h"
#include "physical/components/pipe.h"
#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {
namespace {

using runtime::format_number;

// Element siblings of `name` in its series parent (empty when its parent is not a series).
std::vector<std::string> series_siblings(const SpNetwork& n, const std::string& name) {
  if (n.is_element()) return {};
  for (const auto& p : n.parts()) {
    if (p.is_element() && p.name() == name) {
      std::vector<std::string> out;
      if (n.type() != SpNetwork::Type::Series) return out;
      for (const auto& q : n.parts())
        if (q.is_element() && q.name() != name) out.push_back(q.name());
      return out;
    }
    if (!p.is_element()) {
      const auto names = p.element_names();
      if (std::find(names.begin(), names.end(), name) != names.end())
        return series_siblings(p, name);
    }
  }
  return {};
}

double clamp_note(double v, double lo, double hi, const std::string& what, const char* unit,
                  std::vector<std::string>& notes) {
  if (v < lo || v > hi) {
    const double c = std::clamp(v, lo, hi);
    notes.push_back(what + " " + format_number(v) + " " + unit + " is outside [" +
                    format_number(lo) + ", " + format_number(hi) + "]; starting at " +
                    format_number(c) + " " + unit);
    return c;
  }
  return v;
}

double value_of(const std::map<std::string, double>& values, const std::string& name) {
  const auto it = values.find(name);
  if (it == values.end())
    throw runtime::ParameterError("no linear value for element '" + name +
                                  "' (give it with --values " + name + "=...)");
  if (!(it->second > 0.0) || !std::isfinite(it->second))
    throw runtime::ParameterError("linear value " + name + " = " + format_number(it->second) +
                                  " is not a positive finite number");
  return it->second;
}

}  // namespace

PhysicalParameters PhysicalDesign::apply(const PhysicalParameters& params) const {
  PhysicalParameters p = params;
  p.accumulator.volume = accumulator_volume;
  p.accumulator.precharge_pressure = precharge_pressure;
  return p;
}

nlohmann::json PhysicalDesign::parameters_json() const {
  nlohmann::json j = branch_parameters_json(branch);
  j["accumulator_volume"] = {{"value", accumulator_volume}, {"unit", "m^3"}};
  j["precharge_pressure"] = {{"value", precharge_pressure}, {"unit", "Pa"}};
  return j;
}

void PartBounds::validate() const {
  auto pair = [](const char* name, double lo, double hi) {
    if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi))
      throw runtime::OptionError(std::string("design bounds ") + name + " = [" + format_number(lo) +
                                 ", " + format_number(hi) + "] must satisfy 0 < min < max");
  };
  pair("orifice_diameter", orifice_diameter_min, orifice_diameter_max);
  pair("pipe_diameter", pipe_diameter_min, pipe_diameter_max);
  pair("pipe_length", pipe_length_min, pipe_length_max);
  pair("spring_rate", spring_rate_min, spring_rate_max);
  pair("piston_area", piston_area_min, piston_area_max);
  pair("accumulator_volume", accumulator_volume_min, accumulator_volume_max);
  pair("precharge_ratio", precharge_ratio_min, precharge_ratio_max);
  if (precharge_ratio_max >= 1.0)
    throw runtime::OptionError(
        "design bounds precharge_ratio max = " + format_number(precharge_ratio_max) +
        " must be below 1 (p_pre < p_0)");
}

InitialDesign initial_design(const SpNetwork& network, const std::map<std::string, double>& values,
                             const PhysicalParameters& params, double flow_max,
                             const RealisationRules& rules) {
  params.validate();
  rules.bounds.validate();
  const auto& b = rules.bounds;
  InitialDesign out;
  PhysicalDesign& d = out.design;
  d.branch.network = network;
  const double rho = params.fluid.density, mu = params.fluid.dynamic_viscosity();
  // Pipes first: orifices in series need their laminar resistance.
  std::map<std::string, double> pipe_resistance;
  for (const auto& name : network.element_names()) {
    if (kind_of_element_name(name) != ElementKind::Inertance) continue;
    const double I = value_of(values, name);
    double r_series = 0.0;
    for (const auto& s : series_siblings(network, name))
      if (kind_of_element_name(s) == ElementKind::Resistance) r_series += value_of(values, s);
    const double r_target = r_series > 0.0 ? rules.pipe_resistance_share * r_series
                                           : rules.parasitic_ratio * I * 2.0 * std::numbers::pi *
                                                 rules.reference_frequency;
    double dia = std::sqrt(32.0 * mu * I / (rho * r_target));
    dia = clamp_note(dia, b.pipe_diameter_min, b.pipe_diameter_max, name + " pipe diameter", "m",
                     out.adjustments);
    double len = I * std::numbers::pi * dia * dia / (4.0 * rho);
    len = clamp_note(len, b.pipe_length_min, b.pipe_length_max, name + " pipe length", "m",
                     out.adjustments);
    BranchPart part;
    part.kind = PartKind::kPipe;
    part.pipe =
        PipeParameters{dia, len, 0.0, PipeParameters::coil_for_bore(rules.coil_diameter, dia)};
    d.branch.parts[name] = part;
    pipe_resistance[name] = Pipe(part.pipe, params.fluid, name).laminar_resistance();
  }
  for (const auto& name : network.element_names()) {
    const ElementKind kind = kind_of_element_name(name);
    if (kind == ElementKind::Resistance) {
      double R = value_of(values, name);
      for (const auto& s : series_siblings(network, name))
        if (pipe_resistance.count(s)) R -= pipe_resistance[s];
      R = std::max(R, 0.1 * value_of(values, name));
      double dia = orifice_diameter_for_resistance(R, params.discharge_coefficient, rho, flow_max);
      dia = clamp_note(dia, b.orifice_diameter_min, b.orifice_diameter_max,
                       name + " orifice diameter", "m", out.adjustments);
      BranchPart part;
      part.kind = PartKind::kOrifice;
      part.orifice = params.orifice(dia);
      d.branch.parts[name] = part;
    } else if (kind == ElementKind::Compliance) {
      const double C = value_of(values, name);
      double area = rules.piston_area;
      double k = area * area / C;
      if (k < b.spring_rate_min || k > b.spring_rate_max) {
        k = std::clamp(k, b.spring_rate_min, b.spring_rate_max);
        area = std::sqrt(C * k);
        area = clamp_note(area, b.piston_area_min, b.piston_area_max, name + " piston area", "m^2",
                          out.adjustments);
        k = area * area / C;
        k = clamp_note(k, b.spring_rate_min, b.spring_rate_max, name + " spring rate k_1 + k_2",
                       "N/m", out.adjustments);
      }
      BranchPart part;
      part.kind = PartKind::kDualSpringDevice;
      part.device.piston_area = area;
      part.device.spring_rate_1 = part.device.spring_rate_2 = 0.5 * k;
      d.branch.parts[name] = part;
    }
  }
  const double C_A = value_of(values, "C_A");
  const double p0 = params.system_pressure;
  const double ratio = std::clamp(params.accumulator.precharge_pressure / p0, b.precharge_ratio_min,
                                  b.precharge_ratio_max);
  d.precharge_pressure = ratio * p0;
  const double v_g0 = C_A * params.accumulator.polytropic_index * p0;
  double v_acc = v_g0 * std::pow(1.0 / ratio, 1.0 / params.accumulator.charge_index);
  d.accumulator_volume = clamp_note(v_acc, b.accumulator_volume_min, b.accumulator_volume_max,
                                    "accumulator volume", "m^3", out.adjustments);
  d.branch.validate();
  return out;
}

std::vector<DesignVariable> design_variables(const PhysicalDesign& design,
                                             const PhysicalParameters& params,
                                             const RealisationRules& rules) {
  const PartBounds& b = rules.bounds;
  b.validate();
  std::vector<DesignVariable> v;
  for (const auto& name : design.branch.network.element_names()) {
    switch (part_kind_for(kind_of_element_name(name))) {
      case PartKind::kOrifice:
        v.push_back(
            {name + ".orifice_diameter", "m", b.orifice_diameter_min, b.orifice_diameter_max,
             [name](const PhysicalDesign& d) { return d.branch.parts.at(name).orifice.diameter; },
             [name](PhysicalDesign& d, double x) {
               d.branch.parts.at(name).orifice.diameter = x;
             }});
        break;
      case PartKind::kPipe: {
        // A coil is the rules' diameter (or the design's own when the rules have none), widened
        // to 3 bores when the bore grows (components/pipe.h); a straight pipe stays straight.
        const double own = design.branch.parts.at(name).pipe.coil_diameter;
        const double coil = own > 0.0 && rules.coil_diameter > 0.0 ? rules.coil_diameter : own;
        v.push_back(
            {name + ".pipe_diameter", "m", b.pipe_diameter_min, b.pipe_diameter_max,
             [name](const PhysicalDesign& d) { return d.branch.parts.at(name).pipe.diameter; },
             [name, coil](PhysicalDesign& d, double x) {
               auto& pipe = d.branch.parts.at(name).pipe;
               pipe.diameter = x;
               pipe.coil_diameter = PipeParameters::coil_for_bore(coil, x);
             }});
        v.push_back(
            {name + ".pipe_length", "m", b.pipe_length_min, b.pipe_length_max,
             [name](const PhysicalDesign& d) { return d.branch.parts.at(name).pipe.length; },
             [name](PhysicalDesign& d, double x) { d.branch.parts.at(name).pipe.length = x; }});
        break;
      }
      case PartKind::kDualSpringDevice:
        v.push_back({name + ".spring_rate", "N/m", b.spring_rate_min, b.spring_rate_max,
                     [name](const PhysicalDesign& d) {
                       const auto& dev = d.branch.parts.at(name).device;
                       return dev.spring_rate_1 + dev.spring_rate_2;
                     },
                     [name](PhysicalDesign& d, double x) {
                       auto& dev = d.branch.parts.at(name).device;
                       dev.spring_rate_1 = dev.spring_rate_2 = 0.5 * x;
                     }});
        v.push_back(
            {name + ".piston_area", "m^2", b.piston_area_min, b.piston_area_max,
             [name](const PhysicalDesign& d) { return d.branch.parts.at(name).device.piston_area; },
             [name](PhysicalDesign& d, double x) {
               d.branch.parts.at(name).device.piston_area = x;
             }});
        break;
    }
  }
  v.push_back({"accumulator_volume", "m^3", b.accumulator_volume_min, b.accumulator_volume_max,
               [](const PhysicalDesign& d) { return d.accumulator_volume; },
               [](PhysicalDesign& d, double x) { d.accumulator_volume = x; }});
  const double p0 = params.system_pressure;
  v.push_back({"precharge_pressure", "Pa", b.precharge_ratio_min * p0, b.precharge_ratio_max * p0,
               [](const PhysicalDesign& d) { return d.precharge_pressure; },
               [](PhysicalDesign& d, double x) { d.precharge_pressure = x; }});
  return v;
}

std::map<std::string, double> linearised_values(const PhysicalDesign& design,
                                                const PhysicalParameters& params) {
  std::map<std::string, double> out;
  for (const auto& [name, part] : design.branch.parts) {
    switch (part.kind) {
      case PartKind::kOrifice:
        out[name] = Orifice(part.orifice, params.fluid, name).tangent_resistance(0.0);
        break;
      case PartKind::kPipe: {
        const Pipe pipe(part.pipe, params.fluid, name);
        out[name] = pipe.inertance();
        out[name + ".R_lam"] = pipe.laminar_resistance();
        break;
      }
      case PartKind::kDualSpringDevice: {
        const DualSpringDevice dev(part.device, name);
        out[name] = dev.compliance();
        out[name + ".I_p"] = dev.piston_inertance();
        break;
      }
    }
  }
  const PhysicalParameters p = design.apply(params);
  out["C_A"] = GasAccumulator(p.accumulator, p.fluid, p.system_pressure).linear_compliance();
  return out;
}

}  // namespace hisnet::physical
