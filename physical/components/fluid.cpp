#include "physical/components/fluid.h"

#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {

void FluidProperties::validate(std::string_view prefix) const {
  using runtime::Interval;
  using runtime::ParameterError;
  using runtime::require_in_interval;
  const std::string p(prefix);
  require_in_interval<ParameterError>(p + "fluid_density", density, Interval{100.0, 3000.0, true},
                                      "kg/m^3");
  require_in_interval<ParameterError>(p + "kinematic_viscosity", kinematic_viscosity,
                                      Interval{1e-7, 1e-2}, "m^2/s");
  require_in_interval<ParameterError>(p + "bulk_modulus", bulk_modulus, Interval{1e6, 1e10}, "Pa");
  require_in_interval<ParameterError>(p + "entrained_air_fraction", entrained_air_fraction,
                                      Interval{0.0, 0.1}, "-");
}

}  // namespace hisnet::physical
