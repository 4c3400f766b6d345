#pragma once
/// \file
/// Gas-charged (bladder) accumulator (docs/MODEL.md §4, §6.3, §9).
///
/// Charging: the empty accumulator (gas volume V_acc) is precharged to p_pre and the system is
/// then filled to the static pressure p_0 slowly, with charge index n_c (1 = isothermal):
///   V_g0 = V_acc (p_pre/p_0)^{1/n_c},   liquid V_L0 = V_acc − V_g0.
/// Dynamics: polytropic about the static state, p V_g^n = p_0 V_g0^n, V_g = V_acc − V_L, so
///   p(V_L) = p_0 (V_g0 / (V_acc − V_L))^n        while the bladder is active (V_L > 0).
/// When all liquid has left (V_L <= 0) the bladder rests on the poppet/port and the gas no
/// longer acts: the liquid left in the port (V_port) is compressed with the bulk modulus,
///   p(V_L) = p(0) + (β_e / V_port) V_L          (a stiff end stop; flagged by the model).
/// Small-signal compliance C_A = −dV_g/dp = V_g0/(n p_0) (docs/MODEL.md §4).
/// Stored energy relative to the static state (gas + end stop), E(V_L) = ∫_{V_L0}^{V_L}
/// (p − p_0) dV_L' ≥ 0. Sources: Wolfram SystemModeler GasChargedAccumulator; MathWorks
/// "Gas-Charged Accumulator (IL)" (polytropic gas, hard stop); Hopsan HydraulicAckumulator.

#include <string_view>

#include "physical/components/fluid.h"

namespace hisnet::physical {

struct AccumulatorParameters {
  double volume = 1.4e-3;             ///< V_acc total gas volume when empty (m^3), [1e-6, 0.1]
  double precharge_pressure = 1.5e6;  ///< p_pre absolute (Pa), [1e4, 1e8], < p_0
  double polytropic_index = 1.4;      ///< n of the dynamic gas law (-), [1, 1.7]
  double charge_index = 1.0;          ///< n_c of the slow charge to p_0 (-), [1, 1.7]
  double port_volume = 1e-5;          ///< V_port liquid in the port at the end stop (m^3)

  /// Throws runtime::ParameterError; checks p_pre < system_pressure.
  void validate(std::string_view name, double system_pressure) const;
};

class GasAccumulator {
 public:
  GasAccumulator(const AccumulatorParameters& parameters, const FluidProperties& fluid,
                 double system_pressure, std::string_view name = "accumulator");

  const AccumulatorParameters& parameters() const { return parameters_; }
  double static_gas_volume() const { return v_g0_; }     ///< V_g0 (m^3)
  double static_liquid_volume() const { return v_l0_; }  ///< V_L0 (m^3)
  /// C_A = V_g0 / (n p_0) (m^3/Pa).
  double linear_compliance() const;

  /// Absolute liquid-port pressure p(V_L) (Pa) and dp/dV_L (Pa/m^3).
  double pressure(double liquid_volume) const;
  double pressure_derivative(double liquid_volume) const;
  /// E(V_L) (J), zero at V_L0.
  double stored_energy(double liquid_volume) const;
  /// V_L <= 0: the bladder has bottomed out on the port.
  bool bottomed(double liquid_volume) const { return liquid_volume <= 0.0; }

 private:
  double gas_energy(double gas_volume) const;  // ∫_{V_g}^{V_g0} (p − p_0) dV_g
  AccumulatorParameters parameters_;
  double p0_;
  double v_g0_;
  double v_l0_;
  double stop_stiffness_;
  double p_empty_;  // p(V_L = 0)
};

}  // namespace hisnet::physical
