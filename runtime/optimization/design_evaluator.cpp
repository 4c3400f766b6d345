#include "runtime/optimization/design_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "runtime/errors.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/numerics/adjoint_channel.h"
#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/sensitivity_discretisation.h"
#include "runtime/numerics/stationary_variance.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::optimization {

using runtime::ChannelInput;
using runtime::ChannelOutput;
using runtime::ChannelWorkspace;
using runtime::Discretisation;

DesignEvaluator::DesignEvaluator(const runtime::VehicleParameters& vehicle,
                                 const runtime::CostOptions& options)
    : options_(options) {
  vehicle.validate();
  options_.validate();
  const runtime::Bump bump(options_.bump);
  const runtime::Fishhook fishhook(options_.fishhook);
  const int bump_row = options_.bump.wheel == runtime::Wheel::kLeft ? runtime::half_car::kZrL
                                                                    : runtime::half_car::kZrR;
  bump_input_ =
      runtime::make_channel_input(bump.input_history(options_.step), bump_row, options_.hold);
  roll_input_ = runtime::make_channel_input(fishhook.input_history(vehicle, options_.step),
                                            runtime::half_car::kMx, options_.hold);
  if (options_.ride == runtime::RideCase::kRoughRoad) {
    road_filter_ = runtime::track_filter(options_.road);
  }
}

DesignEvaluator::DesignEvaluator(const runtime::VehicleParameters& vehicle,
                                 const runtime::CostOptions& options,
                                 const FullCarCostOptions& full_car)
    : DesignEvaluator(vehicle, options) {
  full_car_ = std::make_shared<const FullCarDesignEvaluator>(vehicle, options_, full_car);
}

namespace {

// The two channels of the design cost: the bump wheel's road input to the objective output (F_R
// unless CostOptions::output says otherwise), M_x to theta.
struct Channels {
  Eigen::Index bump_in, roll_in, force_out, roll_out;
};

Channels channels_of(const runtime::StateSpace& ss, runtime::Wheel bump_wheel,
                     runtime::half_car::Output objective) {
  namespace hc = runtime::half_car;
  const auto wheel = bump_wheel == runtime::Wheel::kLeft ? hc::kZrL : hc::kZrR;
  return {runtime::input_index(ss, hc::kInputNames[wheel]),
          runtime::input_index(ss, hc::kInputNames[hc::kMx]),
          runtime::output_index(ss, hc::kOutputNames[objective]),
          runtime::output_index(ss, hc::kOutputNames[hc::kTheta])};
}

// The rough road's J as a channel result: the stationary RMS, with max = rms, min = -rms so that
// the peak-norm branches (unused there: the road needs the RMS norm) stay consistent.
runtime::ChannelResult road_result(double variance) {
  runtime::ChannelResult r;
  r.finite = std::isfinite(variance);
  r.rms = std::sqrt(std::max(variance, 0.0));
  r.max = r.peak_abs = r.rms;
  r.min = -r.rms;
  return r;
}

const char* ride_case_name(bool road) {
  return road ? "rough-road (stationary variance)" : "bump (F_R)";
}

}  // namespace

DesignCost DesignEvaluator::evaluate(const runtime::StateSpace& ss,
                                     ChannelWorkspace& workspace) const {
  return evaluate(ss, runtime::poles(ss), workspace);
}

DesignCost DesignEvaluator::evaluate(const runtime::StateSpace& ss,
                                     const Eigen::VectorXcd& sorted_poles,
                                     ChannelWorkspace& workspace) const {
  DesignCost out;
  const Channels ch = channels_of(ss, options_.bump.wheel, options_.output);
  std::string why;
  if (!runtime::is_stable(sorted_poles, &why)) {
    out.message = "unstable: " + why;
    return out;
  }
  // On the road only the fishhook's column is simulated (channel 0), else bump 0 and roll 1.
  const bool road = options_.ride == runtime::RideCase::kRoughRoad;
  const Discretisation disc =
      runtime::discretise(ss, options_.step, options_.hold,
                          road ? std::vector<Eigen::Index>{ch.roll_in}
                               : std::vector<Eigen::Index>{ch.bump_in, ch.roll_in});
  const ChannelOutput roll = runtime::make_channel_output(ss, ch.roll_out, ch.roll_in);
  runtime::ChannelResult b;
  if (road) {
    try {
      b = road_result(
          runtime::stationary_variance(ss, ch.force_out, runtime::road_inputs(ss), road_filter_));
    } catch (const runtime::ModelError& e) {
      out.message = std::string("rough road: ") + e.what();  // a point, not the candidate, fails
      return out;
    }
  } else {
    b = runtime::run_channel(disc, 0, runtime::make_channel_output(ss, ch.force_out, ch.bump_in),
                             bump_input_, workspace);
  }
  const runtime::ChannelResult h =
      runtime::run_channel(disc, road ? 0 : 1, roll, roll_input_, workspace);
  if (!b.finite || !h.finite) {
    out.message = std::string("non-finite response in the ") +
                  (!b.finite ? ride_case_name(road) : "fishhook (theta)") + " simulation";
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

DesignCostGradient DesignEvaluator::evaluate_with_gradient(
    const runtime::StateSpace& ss, const std::vector<runtime::StateSpaceDerivative>& derivatives,
    runtime::SensitivityWorkspace& workspace) const {
  return evaluate_with_gradient(ss, derivatives, runtime::poles(ss), workspace);
}

DesignCostGradient DesignEvaluator::evaluate_with_gradient(
    const runtime::StateSpace& ss, const std::vector<runtime::StateSpaceDerivative>& derivatives,
    const Eigen::VectorXcd& sorted_poles, runtime::SensitivityWorkspace& workspace) const {
  runtime::validate_state_space_derivatives(ss, derivatives);
  DesignCostGradient out;
  DesignCost& cost = out.cost;
  const Channels ch = channels_of(ss, options_.bump.wheel, options_.output);
  const Eigen::Index bump_in = ch.bump_in, roll_in = ch.roll_in;
  const Eigen::Index force_out = ch.force_out, roll_out = ch.roll_out;
  std::string why;
  if (!runtime::is_stable(sorted_poles, &why)) {
    cost.message = "unstable: " + why;
    return out;
  }
  // Nominal blocks from the same discretise() call as evaluate(): the same values (on the road
  // only the fishhook's column, channel 0).
  const bool road = options_.ride == runtime::RideCase::kRoughRoad;
  const int roll_channel = road ? 0 : 1;
  const runtime::SensitivityDiscretisation disc = runtime::discretise_with_sensitivities(
      ss, derivatives, options_.step, options_.hold,
      road ? std::vector<Eigen::Index>{roll_in} : std::vector<Eigen::Index>{bump_in, roll_in});
  const runtime::SensitivityChannelOutput roll =
      runtime::make_sensitivity_channel_output(ss, derivatives, roll_out, roll_in);
  const bool rms = options_.norm == runtime::CostNorm::kRms;
  const bool adjoint = gradient_method_ == GradientMethod::kAdjoint && !rms;
  runtime::SensitivityChannelResult b;
  if (road) {
    // d rms = d variance / (2 rms); max and min follow as +-rms.
    Eigen::VectorXd d_variance;
    try {
      b.value = road_result(runtime::stationary_variance(
          ss, derivatives, force_out, runtime::road_inputs(ss), road_filter_, d_variance));
    } catch (const runtime::ModelError& e) {
      cost.message = std::string("rough road: ") + e.what();
      return out;
    }
    b.d_rms = b.value.rms > 0 ? Eigen::VectorXd(d_variance / (2 * b.value.rms))
                              : Eigen::VectorXd::Zero(d_variance.size());
    b.value.finite = b.value.finite && b.d_rms.allFinite();
    b.d_max = b.d_rms;
    b.d_min = -b.d_rms;
  } else {
    const runtime::SensitivityChannelOutput force =
        runtime::make_sensitivity_channel_output(ss, derivatives, force_out, bump_in);
    b = adjoint
            ? runtime::run_channel_with_adjoint(disc, 0, force, bump_input_, workspace.adjoint)
            : runtime::run_channel_with_sensitivities(disc, 0, force, bump_input_, workspace, rms);
  }
  // The roll's gradient needs only its extremes: the adjoint unless the bump's RMS already runs
  // the forward sensitivities (on the road it does not).
  const bool adjoint_roll = adjoint || (road && gradient_method_ == GradientMethod::kAdjoint);
  const runtime::SensitivityChannelResult h =
      adjoint_roll ? runtime::run_channel_with_adjoint(disc, roll_channel, roll, roll_input_,
                                                       workspace.adjoint)
                   : runtime::run_channel_with_sensitivities(disc, roll_channel, roll, roll_input_,
                                                             workspace);
  if (!b.value.finite || !h.value.finite) {
    cost.message = std::string("non-finite response or sensitivity in the ") +
                   (!b.value.finite ? ride_case_name(road) : "fishhook (theta)") + " simulation";
    return out;
  }
  cost.ok = true;
  cost.J = rms ? b.value.rms : b.value.peak_abs;
  cost.force_max = b.value.max;
  cost.force_min = b.value.min;
  cost.roll_max = h.value.max;
  cost.roll_min = h.value.min;
  out.d_force_max = b.d_max;
  out.d_force_min = b.d_min;
  out.d_roll_max = h.d_max;
  out.d_roll_min = h.d_min;
  // peak_abs = max(max, -min) (the same number as either branch).
  out.d_J =
      rms ? b.d_rms : (cost.force_max > -cost.force_min ? b.d_max : Eigen::VectorXd(-b.d_min));
  return out;
}

}  // namespace hisnet::optimization
