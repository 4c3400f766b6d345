#include "physical/components/accumulator.h"

#include <cmath>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {

using runtime::Interval;
using runtime::ParameterError;
using runtime::require_in_interval;

void AccumulatorParameters::validate(std::string_view name, double system_pressure) const {
  const std::string p(name);
  require_in_interval<ParameterError>(p + ".volume", volume, Interval{1e-6, 0.1}, "m^3");
  require_in_interval<ParameterError>(p + ".precharge_pressure", precharge_pressure,
                                      Interval{1e4, 1e8}, "Pa");
  require_in_interval<ParameterError>(p + ".polytropic_index", polytropic_index, Interval{1.0, 1.7},
                                      "-");
  require_in_interval<ParameterError>(p + ".charge_index", charge_index, Interval{1.0, 1.7}, "-");
  require_in_interval<ParameterError>(p + ".port_volume", port_volume, Interval{1e-8, 1e-2}, "m^3");
  if (!(precharge_pressure < system_pressure))
    throw ParameterError(
        p + ".precharge_pressure = " + runtime::format_number(precharge_pressure) +
        " Pa is not below the system pressure p_0 = " + runtime::format_number(system_pressure) +
        " Pa; the bladder would carry no liquid at static equilibrium (allowed: "
        "p_pre < p_0)");
}

GasAccumulator::GasAccumulator(const AccumulatorParameters& parameters,
                               const FluidProperties& fluid, double system_pressure,
                               std::string_view name)
    : parameters_(parameters), p0_(system_pressure) {
  require_in_interval<ParameterError>("system_pressure", system_pressure, Interval{1e4, 1e8}, "Pa");
  parameters.validate(name, system_pressure);
  fluid.validate();
  v_g0_ = parameters.volume *
          std::pow(parameters.precharge_pressure / system_pressure, 1.0 / parameters.charge_index);
  v_l0_ = parameters.volume - v_g0_;
  stop_stiffness_ = fluid.bulk_modulus / parameters.port_volume;
  p_empty_ = p0_ * std::pow(v_g0_ / parameters.volume, parameters.polytropic_index);
}

double GasAccumulator::linear_compliance() const {
  return v_g0_ / (parameters_.polytropic_index * p0_);
}

double GasAccumulator::pressure(double v_l) const {
  if (v_l <= 0.0) return p_empty_ + stop_stiffness_ * v_l;
  const double v_g = parameters_.volume - v_l;
  if (v_g <= 0.0) return HUGE_VAL;
  return p0_ * std::pow(v_g0_ / v_g, parameters_.polytropic_index);
}

double GasAccumulator::pressure_derivative(double v_l) const {
  if (v_l <= 0.0) return stop_stiffness_;
  const double v_g = parameters_.volume - v_l;
  if (v_g <= 0.0) return HUGE_VAL;
  return parameters_.polytropic_index * pressure(v_l) / v_g;
}

double GasAccumulator::gas_energy(double v_g) const {
  // ∫_{V_g}^{V_g0} (p0 (V_g0/V)^n − p0) dV = p0 V_g0 [expm1(L) − expm1((1−n) L)/(1−n)],
  // L = ln(V_g/V_g0); the n = 1 limit is p0 V_g0 [expm1(L) − L].
  const double n = parameters_.polytropic_index;
  const double L = std::log(v_g / v_g0_);
  const double first = std::expm1(L);
  const double second = std::abs(n - 1.0) < 1e-12 ? L : std::expm1((1.0 - n) * L) / (1.0 - n);
  return p0_ * v_g0_ * (first - second);
}

double GasAccumulator::stored_energy(double v_l) const {
  if (v_l > 0.0) {
    const double v_g = parameters_.volume - v_l;
    return v_g > 0.0 ? gas_energy(v_g) : HUGE_VAL;
  }
  return gas_energy(parameters_.volume) + (p_empty_ - p0_) * v_l +
         0.5 * stop_stiffness_ * v_l * v_l;
}

}  // namespace hisnet::physical
