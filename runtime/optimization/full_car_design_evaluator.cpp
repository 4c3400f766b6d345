#include "runtime/optimization/full_car_design_evaluator.h"

#include <cmath>
#include <limits>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/validation.h"
#include "runtime/vehicle/full_car_model.h"

namespace hisnet::optimization {

namespace fc = runtime::full_car;
using runtime::OptionError;

std::string_view to_string(FullCarLayout layout) {
  return layout == FullCarLayout::kCrossAxle ? "cross-axle" : "per-axle";
}

FullCarLayout full_car_layout_named(std::string_view name) {
  if (name == "cross-axle") return FullCarLayout::kCrossAxle;
  if (name == "per-axle") return FullCarLayout::kPerAxle;
  throw OptionError("full_car.layout",
                    "'" + std::string(name) + "' is not a layout (allowed: cross-axle, per-axle)");
}

fc::Corner full_car_corner_named(std::string_view name, std::string_view option) {
  for (std::size_t i = 0; i < fc::kCornerNames.size(); ++i) {
    if (fc::kCornerNames[i] == name) return static_cast<fc::Corner>(i);
  }
  throw OptionError(std::string(option),
                    "'" + std::string(name) + "' is not a corner (allowed: FL, FR, RL, RR)");
}

nlohmann::ordered_json FullCarCostOptions::to_json() const {
  return {{"layout", std::string(to_string(layout))},
          {"bump_corner", std::string(fc::kCornerNames[static_cast<std::size_t>(bump_corner)])},
          {"braking",
           {{"deceleration_g", braking.deceleration_g},
            {"start_time", braking.start_time},
            {"ramp", braking.ramp},
            {"duration", braking.duration},
            {"gravity", braking.gravity}}},
          {"warp_limit", warp_limit}};
}

void FullCarCostOptions::validate() const {
  if (bump_corner < fc::kFL || bump_corner > fc::kRR) {
    throw OptionError("full_car.bump_corner", std::to_string(static_cast<int>(bump_corner)) +
                                                  " is not a corner (allowed: FL, FR, RL, RR)");
  }
  braking.validate();
  runtime::require_in_interval<OptionError>("full_car.warp_limit", warp_limit, {1.0, 100.0},
                                            "x the benchmark's warp stiffness");
}

// The full car's design takes the half-car cost options' bump, fishhook, step, hold and norm;
// what only the half car has is refused by name.
fc::Output full_car_objective_output(runtime::half_car::Output output,
                                     runtime::full_car::Corner corner) {
  const int c = static_cast<int>(corner);
  switch (output) {
    case runtime::half_car::kFR:
      return static_cast<fc::Output>(fc::kFFL + c);
    case runtime::half_car::kFtR:
      return static_cast<fc::Output>(fc::kFtFL + c);
    case runtime::half_car::kDeltaR:
      return static_cast<fc::Output>(fc::kDeltaFL + c);
    case runtime::half_car::kZddS:
      return fc::kZddS;
    default:
      throw OptionError("cost.output",
                        "'" + std::string(runtime::half_car::kOutputNames[output]) +
                            "' is not a full-car objective; on the full car J is measured at the "
                            "bump's corner: F_R (its strut force), F_tR (its tyre force), Delta_R "
                            "(its travel), or zdd_s (the body's acceleration)");
  }
}

void check_full_car_cost_options(const runtime::CostOptions& cost) {
  cost.validate();  // the road's RMS norm and its options among them
  (void)full_car_objective_output(cost.output, runtime::full_car::kFR);
}

FullCarDesignEvaluator::FullCarDesignEvaluator(const runtime::VehicleParameters& vehicle,
                                               const runtime::CostOptions& cost,
                                               const FullCarCostOptions& options)
    : car_(runtime::FullCarParameters::with_front_axle(vehicle)),
      R_u_(vehicle.R_u),
      R_l_(vehicle.R_l),
      cost_(cost),
      options_(options) {
  vehicle.validate();
  check_full_car_cost_options(cost_);
  options_.validate();
  car_.validate();
  const double h = cost_.step;
  bump_input_ = runtime::make_channel_input(
      runtime::full_car_bump(cost_.bump, options_.bump_corner, false, car_, h),
      options_.bump_corner, cost_.hold);
  roll_input_ = runtime::make_channel_input(runtime::full_car_fishhook(cost_.fishhook, car_, h),
                                            fc::kMx, cost_.hold);
  pitch_input_ = runtime::make_channel_input(runtime::full_car_braking(options_.braking, car_, h),
                                             fc::kMy, cost_.hold);
}

std::vector<runtime::FullCarPipeline> FullCarDesignEvaluator::pipelines(
    const runtime::BranchOperator& G) const {
  return options_.layout == FullCarLayout::kCrossAxle ? runtime::cross_axle_pipelines(R_u_, R_l_, G)
                                                      : runtime::per_axle_pipelines(R_u_, R_l_, G);
}

runtime::StateSpace FullCarDesignEvaluator::state_space(const runtime::BranchOperator& G) const {
  // The layouts' mechanical part in closed form (generated/full_car_state_space.cpp, docs/MODEL.md
  // §3.10): the same model as full_car_port_state_space(car_, pipelines(G)), assembled 3.8 to
  // 6.5 times faster (docs/BENCHMARKS.md).
  return runtime::full_car_state_space(car_, R_u_, R_l_,
                                       options_.layout == FullCarLayout::kCrossAxle
                                           ? runtime::FullCarStarLayout::kCrossAxle
                                           : runtime::FullCarStarLayout::kPerAxle,
                                       G);
}

runtime::StateSpace FullCarDesignEvaluator::state_space(const runtime::NetworkModel& model,
                                                        const runtime::VehicleParameters& vehicle,
                                                        const std::vector<double>& bound) const {
  if (model.is_port_model()) {
    return runtime::full_car_port_state_space(car_, model.full_car_pipelines(vehicle, bound));
  }
  return state_space(model.branch(bound));
}

double static_warp_stiffness(const runtime::StateSpace& ss) {
  const Eigen::Index out = runtime::output_index(ss, fc::kOutputNames[fc::kFtFL]);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(ss.B.cols());
  w(runtime::input_index(ss, fc::kInputNames[fc::kZrFL])) = 1.0;
  w(runtime::input_index(ss, fc::kInputNames[fc::kZrFR])) = -1.0;
  w(runtime::input_index(ss, fc::kInputNames[fc::kZrRL])) = -1.0;
  w(runtime::input_index(ss, fc::kInputNames[fc::kZrRR])) = 1.0;
  // The DC gain y = (D - C A^-1 B) w of a stable model (A nonsingular): the steady state of a
  // held warp (docs/MODEL.md §3.8).
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(ss.A);
  if (!lu.isInvertible()) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd x = lu.solve(ss.B * w);
  return ss.D.row(out).dot(w) - ss.C.row(out).dot(x);
}

FullCarDesignCost FullCarDesignEvaluator::evaluate(const runtime::StateSpace& ss,
                                                   const Eigen::VectorXcd& sorted_poles,
                                                   runtime::ChannelWorkspace& workspace) const {
  FullCarDesignCost out;
  std::string why;
  if (!runtime::is_stable(sorted_poles, &why)) {
    out.message = "unstable: " + why;
    return out;
  }
  const auto corner = static_cast<std::size_t>(options_.bump_corner);
  const Eigen::Index bump_in = runtime::input_index(ss, fc::kInputNames[corner]);
  const Eigen::Index mx_in = runtime::input_index(ss, fc::kInputNames[fc::kMx]);
  const Eigen::Index my_in = runtime::input_index(ss, fc::kInputNames[fc::kMy]);
  const fc::Output objective = full_car_objective_output(cost_.output, options_.bump_corner);
  const Eigen::Index force_out = runtime::output_index(ss, fc::kOutputNames[objective]);
  const bool road = cost_.ride == runtime::RideCase::kRoughRoad;
  const Eigen::Index theta_out = runtime::output_index(ss, fc::kOutputNames[fc::kTheta]);
  const Eigen::Index phi_out = runtime::output_index(ss, fc::kOutputNames[fc::kPhi]);
  // On the road the bump's column is not simulated: channels roll, pitch (0, 1), else bump 0.
  const runtime::Discretisation disc =
      runtime::discretise(ss, cost_.step, cost_.hold,
                          road ? std::vector<Eigen::Index>{mx_in, my_in}
                               : std::vector<Eigen::Index>{bump_in, mx_in, my_in});
  const int roll_channel = road ? 0 : 1;
  // On the road J is the objective's stationary RMS on the four-wheel road (docs/MODEL.md
  // §5.7), carried as a channel result with max = rms, min = -rms, as on the half car.
  runtime::ChannelResult b;
  if (road) {
    try {
      const double rms = runtime::full_car_road_rms(ss, car_, cost_.road)(force_out);
      b.finite = std::isfinite(rms);
      b.rms = b.peak_abs = b.max = rms;
      b.min = -rms;
    } catch (const runtime::ModelError& e) {
      out.message = std::string("four-wheel road: ") + e.what();
      return out;
    }
  } else {
    b = runtime::run_channel(disc, 0, runtime::make_channel_output(ss, force_out, bump_in),
                             bump_input_, workspace);
  }
  const runtime::ChannelResult r =
      runtime::run_channel(disc, roll_channel, runtime::make_channel_output(ss, theta_out, mx_in),
                           roll_input_, workspace);
  const runtime::ChannelResult p =
      runtime::run_channel(disc, roll_channel + 1, runtime::make_channel_output(ss, phi_out, my_in),
                           pitch_input_, workspace);
  if (!b.finite || !r.finite || !p.finite) {
    out.message = std::string("non-finite response in the ") +
                  (!b.finite ? std::string(road ? "four-wheel road (" : "bump (") +
                                   std::string(fc::kOutputNames[objective]) + ")"
                   : !r.finite ? std::string("fishhook (theta)")
                               : std::string("braking (phi)")) +
                  " simulation";
    return out;
  }
  out.warp = static_warp_stiffness(ss);
  if (!std::isfinite(out.warp)) {
    out.message = "no static warp stiffness: the state matrix is singular";
    return out;
  }
  out.ok = true;
  out.J = cost_.norm == runtime::CostNorm::kPeak ? b.peak_abs : b.rms;
  out.force_max = b.max;
  out.force_min = b.min;
  out.roll_max = r.max;
  out.roll_min = r.min;
  out.pitch_max = p.max;
  out.pitch_min = p.min;
  return out;
}

}  // namespace hisnet::optimization
