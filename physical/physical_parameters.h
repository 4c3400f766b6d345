#pragma once
/// \file
/// Parameters of the physical (nonlinear, lumped) HIS of docs/MODEL.md §6.3 and §9, other than the
/// vehicle (runtime::VehicleParameters, which also gives the bore D_b and rod D_r) and the
/// accumulator-branch parts (physical/branch_design.h). Every entry has a name, an SI unit, a
/// default, an allowed range and a description (table()); set()/get() address them by name.
/// Defaults are docs/MODEL.md §6.3 [G] values unless the description says otherwise.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "physical/components/accumulator.h"
#include "physical/components/fluid.h"
#include "physical/components/orifice.h"
#include "physical/components/pipe.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::physical {

/// How the damper valve at each cylinder port is modelled.
enum class ValveModel {
  kOrifice,  ///< sharp-edged orifice (components/orifice.h), diameters d_u, d_l sized by the fit
  /// Linear resistance Δp = R Q with the vehicle's R_u, R_l: a characterised damper valve, as the
  /// network model has it (default; docs/MODEL.md §6.3 on why).
  kLinear,
};
const char* to_string(ValveModel model);
/// "orifice" or "linear"; throws runtime::OptionError otherwise.
ValveModel parse_valve_model(std::string_view text);

struct PhysicalParameters {
  double system_pressure = 2.0e6;          ///< p_0 absolute static pressure (Pa)
  double atmospheric_pressure = 101325.0;  ///< p_atm (Pa)
  double gravity = 9.80665;                ///< g (m/s^2), for the static loads only
  FluidProperties fluid;                   ///< ρ, ν, β_e
  double cylinder_stroke = 0.2;            ///< s, piston at mid-stroke when static (m)
  double chamber_dead_volume = 2e-5;       ///< V_dead per chamber (m^3)
  /// Each chamber → accumulator-node pipe leg: 25 mm (a 1-inch hose) × 1 m (docs/MODEL.md §6.3).
  PipeParameters leg_pipe{0.025, 1.0, 0.0, 0.0};
  double node_volume = 2e-5;      ///< fluid volume of the pipeline node at the accumulator (m^3)
  double junction_volume = 5e-6;  ///< fluid volume of each internal branch junction (m^3)
  ValveModel valve_model = ValveModel::kLinear;
  double upper_valve_diameter = 0.01;  ///< d_u, orifice at the upper chambers (m); sized by the fit
  double lower_valve_diameter = 0.01;  ///< d_l, orifice at the lower chambers (m); sized by the fit
  double discharge_coefficient = 0.7;  ///< C_d of every orifice (-)
  double critical_flow_number = 1000.0;             ///< λ_cr of every orifice (-)
  double orifice_min_transition_pressure = 1000.0;  ///< p_cr,min of every orifice (Pa), numerical
  AccumulatorParameters accumulator;  ///< V_acc, p_pre, n, n_c, V_port (both pipelines)
  /// Absolute pressure (Pa) below which the oil cavitates: flagged, and infeasible unless the
  /// stage's LimitPolicy allows it (physical/simulation.h).
  double cavitation_pressure = 5e3;

  /// One named entry.
  struct Entry {
    std::string name;
    std::string unit;
    double value;
    double min;
    double max;
    std::string description;
  };
  /// Every numeric entry (valve_model aside) with its current value, in a fixed order.
  std::vector<Entry> table() const;
  static std::vector<std::string> names();

  /// Sets / reads one entry by name (ranges checked by validate()). Unknown names throw
  /// runtime::ParameterError listing the allowed ones.
  void set(std::string_view name, double value);
  double get(std::string_view name) const;

  /// Overrides from {"name": number, "valve_model": "orifice"|"linear"}, then validate().
  void apply_json(const nlohmann::json& overrides, std::string_view source_name);
  nlohmann::json to_json() const;

  /// Every range, and the cross-checks p_pre < p_0, cavitation_pressure < p_0. Throws
  /// runtime::ParameterError naming the parameter, its value and the allowed range.
  void validate() const;

  OrificeParameters orifice(double diameter) const;
};

/// Static equilibrium (docs/MODEL.md §9): chambers at p_0, coil springs carrying the rest of the
/// sprung weight. The HIS carries (p_0 − p_atm) A_rod per strut.
struct StaticLoads {
  double his_force;         ///< (p_0 − p_atm) A_rod per strut (N)
  double spring_preload_L;  ///< m_s g l_R/(l_L + l_R) − his_force (N)
  double spring_preload_R;  ///< m_s g l_L/(l_L + l_R) − his_force (N)
  double tyre_load_L;       ///< static tyre load, left (N)
  double tyre_load_R;       ///< static tyre load, right (N)
};
/// Throws runtime::ParameterError when a spring preload would be negative (the HIS alone
/// would lift the body: p_0 too high for the rod area).
StaticLoads static_loads(const runtime::VehicleParameters& vehicle, const PhysicalParameters& p);

}  // namespace hisnet::physical
