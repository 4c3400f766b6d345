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
// Dean number below which a coil's laminar friction equals the straight pipe's (White 1929).
constexpr double kDeanOnset = 11.6;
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
  const Interval coil{3.0 * diameter, 2.0};
  if (coil_diameter != 0.0 && !runtime::in_interval(coil_diameter, coil))
    throw ParameterError(p + ".coil_diameter",
                         runtime::out_of_range_detail(coil_diameter, coil, "m") +
                             "; 0 for a straight pipe, else at least 3 bore diameters");
}

Pipe::Pipe(const PipeParameters& parameters, const FluidProperties& fluid, std::string_view name)
    : parameters_(parameters), density_(fluid.density), nu_(fluid.kinematic_viscosity) {
  parameters.validate(name);
  fluid.validate();
  const double d = parameters.diameter;
  area_ = std::numbers::pi * d * d / 4.0;
  inertance_ = fluid.density * parameters.length / area_;
  laminar_ =
      128.0 * fluid.dynamic_viscosity() * parameters.length / (std::numbers::pi * d * d * d * d);
  if (parameters.coiled()) curvature_ = d / parameters.coil_diameter;
}

double Pipe::coil_length(double wall) const {
  if (!parameters_.coiled()) return parameters_.length;
  const double turns = parameters_.length / (std::numbers::pi * parameters_.coil_diameter);
  return turns * (parameters_.diameter + 2.0 * wall);
}

double Pipe::coil_outer_diameter(double wall) const {
  return parameters_.coil_diameter + parameters_.diameter + 2.0 * wall;
}

void Pipe::coil_factor_laminar(double re, double& c, double& dc) const {
  c = 1.0;
  dc = 0.0;
  const double dean = re * std::sqrt(curvature_);
  if (!(dean > kDeanOnset)) return;
  // White (1929): f_c/f_s = 1 / (1 − w^{1/0.45}), w = 1 − (11.6/De)^0.45.
  const double u = std::pow(kDeanOnset / dean, 0.45);
  const double w = 1.0 - u;
  const double g = std::pow(w, 1.0 / 0.45);
  c = 1.0 / (1.0 - g);
  // dg/dRe = w^{1/0.45 − 1} u / Re (du/dRe = −0.45 u / Re).
  dc = c * c * std::pow(w, 1.0 / 0.45 - 1.0) * u / re;
}

void Pipe::coil_factor_turbulent(double re, double& c, double& dc) const {
  c = 1.0;
  dc = 0.0;
  const double x = re * curvature_ * curvature_;
  if (!(x > 1.0)) return;
  // Ito (1959) in power-law form: f_c/f_s = (Re (d/D_c)²)^{1/20}.
  c = std::pow(x, 0.05);
  dc = 0.05 * c / re;
}

double Pipe::reynolds(double Q) const { return std::abs(Q) / area_ * parameters_.diameter / nu_; }

double Pipe::friction_factor(double re) const {
  double phi = 1.0, dphi = 0.0;
  friction_ratio(re, phi, dphi);
  return 64.0 * phi / re;
}

void Pipe::friction_ratio(double re, double& phi, double& dphi) const {
  // A coil's secondary flow keeps it laminar to a higher Reynolds number: the transition starts
  // at 2100 (1 + 12 √(d/D_c)) (Srinivasan et al. 1970) and is blended over the same 2000 as
  // the straight pipe's 2000–4000.
  const double re_laminar =
      curvature_ > 0.0 ? 2100.0 * (1.0 + 12.0 * std::sqrt(curvature_)) : kReLaminar;
  const double re_turbulent = re_laminar + (kReTurbulent - kReLaminar);
  // Laminar branch: Hagen–Poiseuille (φ = 1) times the coil's laminar factor.
  double c_l = 1.0, dc_l = 0.0;
  if (curvature_ > 0.0 && re < re_turbulent) coil_factor_laminar(re, c_l, dc_l);
  if (re <= re_laminar) {
    phi = c_l;
    dphi = dc_l;
    return;
  }
  // Turbulent branch: Blasius, f = 0.3164 Re^-1/4, so φ_B = 0.3164 Re^{3/4} / 64, times the
  // coil's turbulent factor.
  double c_t = 1.0, dc_t = 0.0;
  if (curvature_ > 0.0) coil_factor_turbulent(re, c_t, dc_t);
  const double phi_b0 = 0.3164 / 64.0 * std::pow(re, 0.75);
  const double phi_b = phi_b0 * c_t;
  const double dphi_b = 0.75 * phi_b0 / re * c_t + phi_b0 * dc_t;
  if (re >= re_turbulent) {
    phi = phi_b;
    dphi = dphi_b;
    return;
  }
  const double x = (re - re_laminar) / (re_turbulent - re_laminar);
  const double s = x * x * (3.0 - 2.0 * x);
  const double ds = 6.0 * x * (1.0 - x) / (re_turbulent - re_laminar);
  phi = (1.0 - s) * c_l + s * phi_b;
  dphi = ds * (phi_b - c_l) + (1.0 - s) * dc_l + s * dphi_b;
}

double Pipe::pressure_drop(double Q) const {
  double phi = 1.0, dphi = 0.0;
  friction_ratio(reynolds(Q), phi, dphi);
  const double local =
      parameters_.local_loss_coefficient * density_ * Q * std::abs(Q) / (2.0 * area_ * area_);
  return laminar_ * Q * phi + local;
}

double Pipe::pressure_drop_derivative(double Q) const {
  double phi = 1.0, dphi = 0.0;
  const double re = reynolds(Q);
  friction_ratio(re, phi, dphi);
  // d/dQ [Q φ(Re(Q))] = φ + Re φ'(Re), since Re ∝ |Q|.
  const double local =
      parameters_.local_loss_coefficient * density_ * std::abs(Q) / (area_ * area_);
  return laminar_ * (phi + re * dphi) + local;
}

}  // namespace hisnet::physical
