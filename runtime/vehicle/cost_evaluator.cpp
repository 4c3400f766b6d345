#include "runtime/vehicle/cost_evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {

const std::vector<half_car::Output>& cost_outputs() {
  static const std::vector<half_car::Output> outputs{
      half_car::kZs, half_car::kZddS, half_car::kDeltaL, half_car::kDeltaR,
      half_car::kFL, half_car::kFR,   half_car::kFtL,    half_car::kFtR};
  return outputs;
}

std::string ride_case_description(const CostOptions& options) {
  if (options.ride == RideCase::kBump) return "the bump";
  return std::string("the ISO 8608 class ") +
         static_cast<char>('A' + static_cast<int>(options.road.road_class)) + " road at " +
         format_number(options.road.speed) + " m/s";
}

std::array<Eigen::Index, 2> road_inputs(const StateSpace& ss) {
  return {input_index(ss, half_car::kInputNames[half_car::kZrL]),
          input_index(ss, half_car::kInputNames[half_car::kZrR])};
}

half_car::Output cost_output_named(std::string_view name) {
  std::string allowed;
  for (const half_car::Output o : cost_outputs()) {
    if (half_car::kOutputNames[o] == name) return o;
    allowed += (allowed.empty() ? "" : ", ") + std::string(half_car::kOutputNames[o]);
  }
  throw OptionError("cost.output", "'" + std::string(name) +
                                       "' is not a bump output J can measure (" + allowed + ")");
}

void CostOptions::validate() const {
  (void)cost_output_named(half_car::kOutputNames.at(static_cast<std::size_t>(output)));
  bump.validate();
  fishhook.validate();
  if (ride == RideCase::kRoughRoad) {
    road.validate();
    if (norm != CostNorm::kRms) {
      throw OptionError("cost.norm",
                        "'peak' is not defined on the rough road, a random load "
                        "case: J there is the stationary RMS; use rms");
    }
    if (output == half_car::kZs) {
      // docs/MODEL.md §5.6: the body follows the road's long waves, whose variance the road
      // model's first-order low corner sets (pi/2 times ISO's band), not the suspension.
      throw OptionError("cost.output",
                        "'z_s' on the rough road measures the road's long waves "
                        "more than the suspension (its RMS is set by the road "
                        "model's low-frequency corner); choose zdd_s, "
                        "Delta_L/R, F_L/R or F_tL/R");
    }
  }
  // At most 0.1 s: the default bump lasts 0.1 s (1 m at 10 m/s), the fishhook dwell 0.25 s.
  // At least the longer window over kMaxSamples: each load case keeps its input and response
  // histories in memory (a few doubles per state and sample), so a 1e-9 s step would ask for
  // gigabytes (std::bad_alloc) instead of being refused with its range.
  const double window = std::max(bump.duration, fishhook.duration);
  require_in_interval<OptionError>("cost.step", step, {window / kMaxSamples, 0.1}, "s");
}

CostEvaluator::CostEvaluator(const VehicleParameters& vehicle, const CostOptions& options)
    : options_(options) {
  vehicle.validate();
  options_.validate();
  const Bump bump(options_.bump);
  const Fishhook fishhook(options_.fishhook);
  const int bump_row = options_.bump.wheel == Wheel::kLeft ? half_car::kZrL : half_car::kZrR;
  bump_input_ = make_channel_input(bump.input_history(options_.step), bump_row, options_.hold);
  roll_input_ = make_channel_input(fishhook.input_history(vehicle, options_.step), half_car::kMx,
                                   options_.hold);
  if (options_.ride == RideCase::kRoughRoad) road_filter_ = track_filter(options_.road);
}

CostResult CostEvaluator::evaluate(const StateSpace& ss) const {
  CostWorkspace workspace;
  return evaluate(ss, workspace);
}

CostResult CostEvaluator::evaluate(const StateSpace& ss, CostWorkspace& workspace) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Index bump_in = input_index(
      ss,
      half_car::kInputNames[options_.bump.wheel == Wheel::kLeft ? half_car::kZrL : half_car::kZrR]);
  const Eigen::Index roll_in = input_index(ss, half_car::kInputNames[half_car::kMx]);
  const Eigen::Index force_out = output_index(ss, half_car::kOutputNames[options_.output]);
  const Eigen::Index roll_out = output_index(ss, half_car::kOutputNames[half_car::kTheta]);

  CostResult result;
  std::string why;
  if (!is_stable(ss, &why)) {
    result.status = CostStatus::kUnstable;
    result.message = why;
    result.J = result.peak_roll = kInf;
    return result;
  }
  // On the road only the fishhook's column is simulated (channel 0), else bump 0 and roll 1.
  const bool road = options_.ride == RideCase::kRoughRoad;
  const Discretisation disc = discretise(
      ss, options_.step, options_.hold,
      road ? std::vector<Eigen::Index>{roll_in} : std::vector<Eigen::Index>{bump_in, roll_in});
  const ChannelOutput force = runtime::make_channel_output(ss, force_out, bump_in);
  const ChannelOutput roll = runtime::make_channel_output(ss, roll_out, roll_in);
  ChannelResult bump;
  if (road) {
    const std::array<Eigen::Index, 2> tracks = road_inputs(ss);
    double variance = 0.0;
    try {
      variance = stationary_variance(ss, force_out, tracks, road_filter_);
    } catch (const ModelError& e) {
      // A pole within rounding of the axis (stable by is_stable's margin, not by the solver's).
      result.status = CostStatus::kUnstable;
      result.message = std::string("rough road: ") + e.what();
      result.J = result.peak_roll = kInf;
      return result;
    }
    bump.finite = std::isfinite(variance);
    bump.rms = std::sqrt(std::max(variance, 0.0));
  } else {
    bump = run_channel(disc, 0, force, bump_input_, workspace.channel);
  }
  const ChannelResult hook = run_channel(disc, road ? 0 : 1, roll, roll_input_, workspace.channel);
  if (!bump.finite || !hook.finite) {
    result.status = CostStatus::kNonFinite;
    result.message = std::string("non-finite response in the ") +
                     (!bump.finite ? (road ? "rough-road (stationary variance)" : "bump (F_R)")
                                   : "fishhook (theta)") +
                     " simulation";
    result.J = result.peak_roll = kInf;
    return result;
  }
  result.J = options_.norm == CostNorm::kPeak ? bump.peak_abs : bump.rms;
  result.peak_roll = hook.peak_abs;
  return result;
}

}  // namespace hisnet::runtime
