#include "physical/components/orifice.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {

using runtime::Interval;
using runtime::ParameterError;
using runtime::require_in_interval;

void OrificeParameters::validate(std::string_view name) const {
  const std::string p(name);
  require_in_interval<ParameterError>(p + ".diameter", diameter, Interval{1e-4, 0.2}, "m");
  require_in_interval<ParameterError>(p + ".discharge_coefficient", discharge_coefficient,
                                      Interval{0.05, 1.0}, "-");
  require_in_interval<ParameterError>(p + ".critical_flow_number", critical_flow_number,
                                      Interval{1.0, 1e6}, "-");
  require_in_interval<ParameterError>(p + ".min_transition_pressure", min_transition_pressure,
                                      Interval{0.0, 1e6}, "Pa");
}

Orifice::Orifice(const OrificeParameters& parameters, const FluidProperties& fluid,
                 std::string_view name)
    : parameters_(parameters), density_(fluid.density) {
  parameters.validate(name);
  fluid.validate();
  const double d = parameters.diameter;
  area_ = std::numbers::pi * d * d / 4.0;
  gain_ = parameters.discharge_coefficient * area_ * std::sqrt(2.0 / fluid.density);
  const double lam = parameters.critical_flow_number * fluid.kinematic_viscosity / d;
  p_cr_ = std::max(fluid.density / 8.0 * lam * lam, parameters.min_transition_pressure);
}

double Orifice::flow(double dp) const {
  return gain_ * dp / std::sqrt(std::sqrt(dp * dp + p_cr_ * p_cr_));
}

double Orifice::flow_derivative(double dp) const {
  // d/dΔp [Δp (Δp²+p²)^{-1/4}] = (Δp²/2 + p²) (Δp²+p²)^{-5/4}
  const double s = dp * dp + p_cr_ * p_cr_;
  return gain_ * (0.5 * dp * dp + p_cr_ * p_cr_) / (s * std::sqrt(std::sqrt(s)));
}

double Orifice::pressure_drop(double Q) const {
  const double w = Q * Q / (gain_ * gain_);
  const double dp = std::sqrt(0.5 * w * (w + std::sqrt(w * w + 4.0 * p_cr_ * p_cr_)));
  return Q < 0.0 ? -dp : dp;
}

double Orifice::tangent_resistance(double Q) const {
  return 1.0 / flow_derivative(pressure_drop(Q));
}

double Orifice::turbulent_pressure_drop(double Q) const {
  const double c = parameters_.discharge_coefficient * area_;
  return density_ * Q * std::abs(Q) / (2.0 * c * c);
}

double equivalent_linear_resistance(double diameter, double discharge_coefficient, double density,
                                    double flow_max) {
  require_in_interval<ParameterError>("orifice diameter", diameter, Interval{0.0, 1.0, true}, "m");
  require_in_interval<ParameterError>("flow_max", flow_max, Interval{0.0, 10.0, true}, "m^3/s");
  const double a = std::numbers::pi * diameter * diameter / 4.0;
  const double c = discharge_coefficient * a;
  return 3.0 / 8.0 * density * flow_max / (c * c);
}

double orifice_diameter_for_resistance(double resistance, double discharge_coefficient,
                                       double density, double flow_max) {
  require_in_interval<ParameterError>("resistance", resistance, Interval{0.0, 1e16, true},
                                      "Pa s/m^3");
  require_in_interval<ParameterError>("flow_max", flow_max, Interval{0.0, 10.0, true}, "m^3/s");
  const double a2 =
      3.0 / 8.0 * density * flow_max / (discharge_coefficient * discharge_coefficient * resistance);
  return std::sqrt(std::sqrt(a2 * 16.0 / (std::numbers::pi * std::numbers::pi)));
}

}  // namespace hisnet::physical
