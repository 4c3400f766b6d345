#include "physical/components/dual_spring_device.h"

#include <cmath>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {

using runtime::Interval;
using runtime::ParameterError;
using runtime::require_in_interval;

void DualSpringDeviceParameters::validate(std::string_view name) const {
  const std::string p(name);
  require_in_interval<ParameterError>(p + ".piston_area", piston_area, Interval{1e-5, 0.1}, "m^2");
  require_in_interval<ParameterError>(p + ".spring_rate_1", spring_rate_1, Interval{1.0, 1e9},
                                      "N/m");
  require_in_interval<ParameterError>(p + ".spring_rate_2", spring_rate_2, Interval{1.0, 1e9},
                                      "N/m");
  require_in_interval<ParameterError>(p + ".piston_mass", piston_mass, Interval{1e-3, 100.0}, "kg");
  require_in_interval<ParameterError>(p + ".seal_damping", seal_damping, Interval{0.0, 1e6},
                                      "N s/m");
  require_in_interval<ParameterError>(p + ".travel_limit", travel_limit, Interval{1e-4, 1.0}, "m");
  require_in_interval<ParameterError>(p + ".end_stop_stiffness", end_stop_stiffness,
                                      Interval{1e3, 1e12}, "N/m");
}

DualSpringDevice::DualSpringDevice(const DualSpringDeviceParameters& parameters,
                                   std::string_view name)
    : parameters_(parameters) {
  parameters.validate(name);
  k_ = parameters.spring_rate_1 + parameters.spring_rate_2;
}

double DualSpringDevice::compliance() const {
  return parameters_.piston_area * parameters_.piston_area / k_;
}

double DualSpringDevice::piston_inertance() const {
  return parameters_.piston_mass / (parameters_.piston_area * parameters_.piston_area);
}

double DualSpringDevice::end_stop_force(double x) const {
  const double lim = parameters_.travel_limit;
  if (x > lim) return -parameters_.end_stop_stiffness * (x - lim);
  if (x < -lim) return -parameters_.end_stop_stiffness * (x + lim);
  return 0.0;
}

double DualSpringDevice::acceleration(double x, double u, double dp) const {
  return (parameters_.piston_area * dp - k_ * x - parameters_.seal_damping * u +
          end_stop_force(x)) /
         parameters_.piston_mass;
}

bool DualSpringDevice::within_travel(double x) const {
  return std::abs(x) <= parameters_.travel_limit;
}

double DualSpringDevice::stored_energy(double x, double u) const {
  const double pen = std::abs(x) - parameters_.travel_limit;
  const double stop = pen > 0.0 ? 0.5 * parameters_.end_stop_stiffness * pen * pen : 0.0;
  return 0.5 * k_ * x * x + 0.5 * parameters_.piston_mass * u * u + stop;
}

}  // namespace hisnet::physical
