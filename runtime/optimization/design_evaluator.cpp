#include "runtime/optimization/design_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "runtime/discretisation.h"
#include "runtime/errors.h"
#include "runtime/half_car_model.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"

namespace hisnet::optimization {

using runtime::ChannelInput;
using runtime::ChannelOutput;
using runtime::ChannelWorkspace;
using runtime::Discretisation;

DesignEvaluator::DesignEvaluator(const runtime::VehicleParameters& vehicle,
                                 const runtime::CostOptions& options)
    : options_(options) {
  vehicle.validate();
  options_.bump.validate();
  options_.fishhook.validate();
  if (!(std::isfinite(options_.step) && options_.step > 0 && options_.step <= 0.1)) {
    throw runtime::OptionError("simulation step = " + std::to_string(options_.step) +
                               " s is out of range (0, 0.1]");
  }
  const runtime::Bump bump(options_.bump);
  const runtime::Fishhook fishhook(options_.fishhook);
  const int bump_row = options_.bump.wheel == runtime::Wheel::kLeft ? runtime::half_car::kZrL
                                                                    : runtime::half_car::kZrR;
  bump_input_ =
      runtime::make_channel_input(bump.input_history(options_.step), bump_row, options_.hold);
  roll_input_ = runtime::make_channel_input(fishhook.input_history(vehicle, options_.step),
                                            runtime::half_car::kMx, options_.hold);
}

DesignCost DesignEvaluator::evaluate(const runtime::StateSpace& ss,
                                     ChannelWorkspace& workspace) const {
  return evaluate(ss, runtime::poles(ss), workspace);
}

DesignCost DesignEvaluator::evaluate(const runtime::StateSpace& ss,
                                     const Eigen::VectorXcd& sorted_poles,
                                     ChannelWorkspace& workspace) const {
  namespace hc = runtime::half_car;
  DesignCost out;
  const auto wheel = options_.bump.wheel == runtime::Wheel::kLeft ? hc::kZrL : hc::kZrR;
  const Eigen::Index bump_in = runtime::input_index(ss, hc::kInputNames[wheel]);
  const Eigen::Index roll_in = runtime::input_index(ss, hc::kInputNames[hc::kMx]);
  const Eigen::Index force_out = runtime::output_index(ss, hc::kOutputNames[hc::kFR]);
  const Eigen::Index roll_out = runtime::output_index(ss, hc::kOutputNames[hc::kTheta]);
  std::string why;
  if (!runtime::is_stable(sorted_poles, &why)) {
    out.message = "unstable: " + why;
    return out;
  }
  const Discretisation disc =
      runtime::discretise(ss, options_.step, options_.hold, {bump_in, roll_in});
  const ChannelOutput force = runtime::make_channel_output(ss, force_out, bump_in);
  const ChannelOutput roll = runtime::make_channel_output(ss, roll_out, roll_in);
  const runtime::ChannelResult b = runtime::run_channel(disc, 0, force, bump_input_, workspace);
  const runtime::ChannelResult h = runtime::run_channel(disc, 1, roll, roll_input_, workspace);
  if (!b.finite || !h.finite) {
    out.message = std::string("non-finite response in the ") +
                  (!b.finite ? "bump (F_R)" : "fishhook (theta)") + " simulation";
    return out;
  }
  out.ok = true;
  out.J = options_.norm == runtime::CostNorm::kPeak ? b.peak_abs : b.rms;
  out.force_max = b.max;
  out.force_min = b.min;
  out.roll_max = h.max;
  out.roll_min = h.min;
  return out;
}

}  // namespace hisnet::optimization
