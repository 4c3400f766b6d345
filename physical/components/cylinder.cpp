#include "physical/components/cylinder.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {

using runtime::Interval;
using runtime::ParameterError;
using runtime::require_in_interval;

void CylinderParameters::validate(std::string_view name) const {
  const std::string p(name);
  require_in_interval<ParameterError>(p + ".bore", bore, Interval{1e-3, 1.0}, "m");
  require_in_interval<ParameterError>(p + ".rod", rod, Interval{0.0, 1.0, true}, "m");
  if (!(rod < bore))
    throw ParameterError(p + ".rod = " + runtime::format_number(rod) + " m is not below the bore " +
                         runtime::format_number(bore) + " m (allowed: 0 < D_r < D_b)");
  require_in_interval<ParameterError>(p + ".stroke", stroke, Interval{0.01, 2.0}, "m");
  require_in_interval<ParameterError>(p + ".dead_volume", dead_volume, Interval{1e-7, 1e-2}, "m^3");
}

Cylinder::Cylinder(const CylinderParameters& parameters, std::string_view name)
    : parameters_(parameters) {
  parameters.validate(name);
  a_l_ = std::numbers::pi * parameters.bore * parameters.bore / 4.0;
  a_u_ = std::numbers::pi * (parameters.bore * parameters.bore - parameters.rod * parameters.rod) /
         4.0;
}

double Cylinder::lower_volume(double x) const {
  const double v = parameters_.dead_volume + a_l_ * (0.5 * parameters_.stroke - x);
  return std::max(v, 0.1 * parameters_.dead_volume);
}

double Cylinder::upper_volume(double x) const {
  const double v = parameters_.dead_volume + a_u_ * (0.5 * parameters_.stroke + x);
  return std::max(v, 0.1 * parameters_.dead_volume);
}

bool Cylinder::within_stroke(double x) const { return std::abs(x) <= 0.5 * parameters_.stroke; }

}  // namespace hisnet::physical
