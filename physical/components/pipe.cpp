#include "physical/components/pipe.h"

#include <cmath>
#include <numbers>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {
namespace {
constexpr double kReLaminar = 2000.0;
constexpr double kReTurbulent = 4000.0;
}  // namespace

using runtime::Interval;
using runtime::ParameterError;
using runtime::require_in_interval;

void PipeParameters::validate(std::string_view name) const {
  const std::string p(name);
  require_in_interval<ParameterError>(p + ".diameter", diameter, Interval{1e-3, 0.2}, "m");
  require_in_interval<ParameterError>(p + ".length", length, Interval{1e-3, 100.0}, "m");
  require_in_interval<ParameterError>(p + ".local_loss_coefficient", local_loss_coefficient,
                                      Interval{0.0, 100.0}, "-");
}

StraightPipe::StraightPipe(const PipeParameters& parameters, const FluidProperties& fluid,
                           std::string_view name)
    : parameters_(parameters), density_(fluid.density), nu_(fluid.kinematic_viscosity) {
  parameters.validate(name);
  fluid.validate();
  const double d = parameters.diameter;
  area_ = std::numbers::pi * d * d / 4.0;
  inertance_ = fluid.density * parameters.length / area_;
  laminar_ =
      128.0 * fluid.dynamic_viscosity() * parameters.length / (std::numbers::pi * d * d * d * d);
}

double StraightPipe::reynolds(double Q) const {
  return std::abs(Q) / area_ * parameters_.diameter / nu_;
}

double StraightPipe::friction_factor(double re) const {
  double phi = 1.0, dphi = 0.0;
  friction_ratio(re, phi, dphi);
  return 64.0 * phi / re;
}

void StraightPipe::friction_ratio(double re, double& phi, double& dphi) const {
  if (re <= kReLaminar) {
    phi = 1.0;
    dphi = 0.0;
    return;
  }
  // Blasius: f = 0.3164 Re^-1/4, so φ_B = 0.3164 Re^{3/4} / 64.
  const double phi_b = 0.3164 / 64.0 * std::pow(re, 0.75);
  const double dphi_b = 0.75 * phi_b / re;
  if (re >= kReTurbulent) {
    phi = phi_b;
    dphi = dphi_b;
    return;
  }
  const double x = (re - kReLaminar) / (kReTurbulent - kReLaminar);
  const double s = x * x * (3.0 - 2.0 * x);
  const double ds = 6.0 * x * (1.0 - x) / (kReTurbulent - kReLaminar);
  phi = (1.0 - s) + s * phi_b;
  dphi = ds * (phi_b - 1.0) + s * dphi_b;
}

double StraightPipe::pressure_drop(double Q) const {
  double phi = 1.0, dphi = 0.0;
  friction_ratio(reynolds(Q), phi, dphi);
  const double local =
      parameters_.local_loss_coefficient * density_ * Q * std::abs(Q) / (2.0 * area_ * area_);
  return laminar_ * Q * phi + local;
}

double StraightPipe::pressure_drop_derivative(double Q) const {
  double phi = 1.0, dphi = 0.0;
  const double re = reynolds(Q);
  friction_ratio(re, phi, dphi);
  // d/dQ [Q φ(Re(Q))] = φ + Re φ'(Re), since Re ∝ |Q|.
  const double local =
      parameters_.local_loss_coefficient * density_ * std::abs(Q) / (area_ * area_);
  return laminar_ * (phi + re * dphi) + local;
}

}  // namespace hisnet::physical
