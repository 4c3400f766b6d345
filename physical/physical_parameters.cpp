#include "physical/physical_parameters.h"

#include <algorithm>
#include <functional>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {
namespace {

using runtime::Interval;
using runtime::ParameterError;

struct Spec {
  const char* name;
  const char* unit;
  double min;
  double max;
  bool min_open;
  const char* description;
  std::function<double&(PhysicalParameters&)> ref;
};

const std::vector<Spec>& specs() {
  using P = PhysicalParameters;
  static const std::vector<Spec> table = {
      {"system_pressure", "Pa", 1e5, 1e8, false, "absolute static system pressure p_0",
       [](P& p) -> double& { return p.system_pressure; }},
      {"atmospheric_pressure", "Pa", 0.0, 2e5, false, "ambient pressure on the rod p_atm",
       [](P& p) -> double& { return p.atmospheric_pressure; }},
      {"gravity", "m/s^2", 0.0, 100.0, false, "gravitational acceleration (static loads)",
       [](P& p) -> double& { return p.gravity; }},
      {"fluid_density", "kg/m^3", 100.0, 3000.0, true, "oil density rho_0 (mineral oil)",
       [](P& p) -> double& { return p.fluid.density; }},
      {"kinematic_viscosity", "m^2/s", 1e-7, 1e-2, false, "oil kinematic viscosity nu (20 cSt)",
       [](P& p) -> double& { return p.fluid.kinematic_viscosity; }},
      {"bulk_modulus", "Pa", 1e6, 1e10, false,
       "effective bulk modulus beta_e of the liquid (oil, reduced for hoses)",
       [](P& p) -> double& { return p.fluid.bulk_modulus; }},
      {"entrained_air_fraction", "-", 0.0, 0.1, false,
       "volume fraction of entrained air at atmospheric pressure (0: pure liquid)",
       [](P& p) -> double& { return p.fluid.entrained_air_fraction; }},
      {"cylinder_stroke", "m", 0.01, 2.0, false, "cylinder stroke s (piston mid-stroke at rest)",
       [](P& p) -> double& { return p.cylinder_stroke; }},
      {"chamber_dead_volume", "m^3", 1e-7, 1e-2, false, "dead volume of each cylinder chamber",
       [](P& p) -> double& { return p.chamber_dead_volume; }},
      {"leg_pipe_diameter", "m", 1e-3, 0.2, false,
       "inner diameter of each chamber-to-accumulator pipe leg",
       [](P& p) -> double& { return p.leg_pipe.diameter; }},
      {"leg_pipe_length", "m", 1e-3, 100.0, false,
       "length of each chamber-to-accumulator pipe leg (two per pipeline)",
       [](P& p) -> double& { return p.leg_pipe.length; }},
      {"leg_local_loss_coefficient", "-", 0.0, 100.0, false,
       "local (bend/fitting) loss coefficient of each pipe leg",
       [](P& p) -> double& { return p.leg_pipe.local_loss_coefficient; }},
      {"node_volume", "m^3", 1e-8, 1e-2, false,
       "fluid volume of the pipeline node at the accumulator (plus the legs' volume)",
       [](P& p) -> double& { return p.node_volume; }},
      {"junction_volume", "m^3", 1e-8, 1e-2, false,
       "fluid volume of each internal junction of the accumulator branch",
       [](P& p) -> double& { return p.junction_volume; }},
      {"upper_valve_diameter", "m", 1e-4, 0.2, false,
       "damper-valve orifice diameter at the upper chambers d_u (sized by the fit to R_u)",
       [](P& p) -> double& { return p.upper_valve_diameter; }},
      {"lower_valve_diameter", "m", 1e-4, 0.2, false,
       "damper-valve orifice diameter at the lower chambers d_l (sized by the fit to R_l)",
       [](P& p) -> double& { return p.lower_valve_diameter; }},
      {"discharge_coefficient", "-", 0.05, 1.0, false, "orifice discharge coefficient C_d",
       [](P& p) -> double& { return p.discharge_coefficient; }},
      {"critical_flow_number", "-", 1.0, 1e6, false,
       "orifice laminar-turbulent transition flow number lambda_cr",
       [](P& p) -> double& { return p.critical_flow_number; }},
      {"orifice_min_transition_pressure", "Pa", 0.0, 1e6, false,
       "numerical regularisation: every orifice's laminar zone is at least this wide",
       [](P& p) -> double& { return p.orifice_min_transition_pressure; }},
      {"accumulator_volume", "m^3", 1e-6, 0.1, false, "accumulator total gas volume V_acc",
       [](P& p) -> double& { return p.accumulator.volume; }},
      {"precharge_pressure", "Pa", 1e4, 1e8, false,
       "accumulator absolute precharge p_pre (must be below p_0)",
       [](P& p) -> double& { return p.accumulator.precharge_pressure; }},
      {"polytropic_index", "-", 1.0, 1.7, false, "gas polytropic index n of the dynamics",
       [](P& p) -> double& { return p.accumulator.polytropic_index; }},
      {"charge_index", "-", 1.0, 1.7, false,
       "gas index n_c of the slow charge from p_pre to p_0 (1 = isothermal)",
       [](P& p) -> double& { return p.accumulator.charge_index; }},
      {"accumulator_port_volume", "m^3", 1e-8, 1e-2, false,
       "liquid volume in the accumulator port (end-stop stiffness beta_e/V_port)",
       [](P& p) -> double& { return p.accumulator.port_volume; }},
      {"cavitation_pressure", "Pa", 0.0, 1e8, true,
       "absolute pressure below which the oil cavitates (a run that reaches it is infeasible "
       "unless --allow-cavitation)",
       [](P& p) -> double& { return p.cavitation_pressure; }},
  };
  return table;
}

const Spec& find(std::string_view name) {
  for (const auto& s : specs())
    if (name == s.name) return s;
  std::string allowed;
  for (const auto& s : specs()) allowed += (allowed.empty() ? "" : ", ") + std::string(s.name);
  throw ParameterError("unknown physical parameter '" + std::string(name) +
                       "'; allowed: valve_model, " + allowed);
}

}  // namespace

const char* to_string(ValveModel model) {
  return model == ValveModel::kLinear ? "linear" : "orifice";
}

ValveModel parse_valve_model(std::string_view text) {
  if (text == "orifice") return ValveModel::kOrifice;
  if (text == "linear") return ValveModel::kLinear;
  throw runtime::OptionError("valve_model = '" + std::string(text) +
                             "' is not allowed; use 'orifice' or 'linear'");
}

std::vector<PhysicalParameters::Entry> PhysicalParameters::table() const {
  std::vector<Entry> out;
  auto& self = const_cast<PhysicalParameters&>(*this);
  for (const auto& s : specs())
    out.push_back({s.name, s.unit, s.ref(self), s.min, s.max, s.description});
  return out;
}

std::vector<std::string> PhysicalParameters::names() {
  std::vector<std::string> out;
  for (const auto& s : specs()) out.emplace_back(s.name);
  return out;
}

void PhysicalParameters::set(std::string_view name, double value) { find(name).ref(*this) = value; }

double PhysicalParameters::get(std::string_view name) const {
  return find(name).ref(const_cast<PhysicalParameters&>(*this));
}

void PhysicalParameters::apply_json(const nlohmann::json& overrides, std::string_view source) {
  const std::string src(source);
  if (!overrides.is_object())
    throw ParameterError(src + ": physical parameters must be a JSON object {\"name\": value}");
  for (const auto& [key, value] : overrides.items()) {
    if (key == "comment") continue;
    if (key == "valve_model") {
      if (!value.is_string())
        throw ParameterError(src + ": valve_model must be the string \"orifice\" or \"linear\"");
      valve_model = parse_valve_model(value.get<std::string>());
      continue;
    }
    if (!value.is_number())
      throw ParameterError(src + ": physical parameter '" + key + "' must be a number");
    try {
      set(key, value.get<double>());
    } catch (const ParameterError& e) {
      throw ParameterError(src + ": " + e.what());
    }
  }
  try {
    validate();
  } catch (const ParameterError& e) {
    throw ParameterError(src + ": " + e.what());
  }
}

nlohmann::json PhysicalParameters::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  j["valve_model"] = to_string(valve_model);
  for (const auto& e : table()) j[e.name] = e.value;
  return j;
}

void PhysicalParameters::validate() const {
  for (const auto& s : specs())
    runtime::require_in_interval<ParameterError>(s.name,
                                                 s.ref(const_cast<PhysicalParameters&>(*this)),
                                                 Interval{s.min, s.max, s.min_open}, s.unit);
  fluid.validate();
  leg_pipe.validate("leg_pipe");
  accumulator.validate("accumulator", system_pressure);
  if (!(cavitation_pressure < system_pressure))
    throw ParameterError("cavitation_pressure = " + runtime::format_number(cavitation_pressure) +
                         " Pa is not below system_pressure = " +
                         runtime::format_number(system_pressure) + " Pa (allowed: < p_0)");
  if (!(atmospheric_pressure < system_pressure))
    throw ParameterError("atmospheric_pressure = " + runtime::format_number(atmospheric_pressure) +
                         " Pa is not below system_pressure = " +
                         runtime::format_number(system_pressure) + " Pa (allowed: < p_0)");
}

OrificeParameters PhysicalParameters::orifice(double diameter) const {
  return OrificeParameters{diameter, discharge_coefficient, critical_flow_number,
                           orifice_min_transition_pressure};
}

StaticLoads static_loads(const runtime::VehicleParameters& v, const PhysicalParameters& p) {
  StaticLoads s{};
  const double rod_area = 3.14159265358979323846 * v.D_r * v.D_r / 4.0;
  s.his_force = (p.system_pressure - p.atmospheric_pressure) * rod_area;
  const double weight = v.m_s * p.gravity;
  const double share_L = weight * v.l_R / (v.l_L + v.l_R);
  const double share_R = weight * v.l_L / (v.l_L + v.l_R);
  s.spring_preload_L = share_L - s.his_force;
  s.spring_preload_R = share_R - s.his_force;
  s.tyre_load_L = share_L + v.m_uL * p.gravity;
  s.tyre_load_R = share_R + v.m_uR * p.gravity;
  const double worst = std::min(s.spring_preload_L, s.spring_preload_R);
  if (worst < 0.0)
    throw ParameterError(
        "system_pressure = " + runtime::format_number(p.system_pressure) +
        " Pa makes the static HIS force (p_0 - p_atm) A_rod = " +
        runtime::format_number(s.his_force) + " N exceed the sprung load share " +
        runtime::format_number(std::min(share_L, share_R)) +
        " N: the coil-spring preload would be negative (allowed: p_0 <= p_atm + share/A_rod = " +
        runtime::format_number(p.atmospheric_pressure + std::min(share_L, share_R) / rod_area) +
        " Pa)");
  return s;
}

}  // namespace hisnet::physical
