#pragma once
/// \file
/// The design study's cost and constraints on the 7-DOF full car (docs/MODEL.md §5.8, issue
/// 17): the candidate network's branch G(s) at the accumulator branch of every pipeline of a
/// layout (cross-axle or per-axle), J from the strut force at the bump's corner over a
/// single-wheel bump (peak or RMS), and three constraints against the benchmark: the signed
/// extremes of the roll angle in the fishhook, those of the pitch angle in braking, and the
/// static warp stiffness. The full-car form of runtime/optimization/design_evaluator.h.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/load_cases/full_car_load_cases.h"
#include "runtime/models/network_model.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/vehicle/full_car_parameters.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::optimization {

/// Which pipelines the candidate branch sits in (runtime/vehicle/full_car_port_model.h).
enum class FullCarLayout { kCrossAxle, kPerAxle };
/// "cross-axle", "per-axle".
std::string_view to_string(FullCarLayout layout);
/// The layout of a name; throws OptionError ("full_car.layout", the value, the names).
FullCarLayout full_car_layout_named(std::string_view name);
/// The corner of a name ("FL", ...); throws OptionError naming `option`.
runtime::full_car::Corner full_car_corner_named(std::string_view name, std::string_view option);

/// What the full-car design study adds to runtime::CostOptions (whose bump, fishhook, step,
/// hold and norm it shares; the bump's `wheel` is replaced by bump_corner).
struct FullCarCostOptions {
  FullCarLayout layout = FullCarLayout::kCrossAxle;
  /// The corner that crosses the bump; J measures the strut force F at that corner.
  runtime::full_car::Corner bump_corner = runtime::full_car::kFR;
  runtime::BrakingOptions braking;
  /// The warp constraint: warp stiffness <= warp_limit x the benchmark's, in [1, 100]. 1 (the
  /// default) keeps it no higher; in the cross-axle layout the warp and the roll stiffness both
  /// grow with the branch's static stiffness G(0), so with 1 a network of constant stiffness
  /// has almost no room (docs/MODEL.md §5.8).
  double warp_limit = 1.0;
  /// Every field, for config hashes.
  nlohmann::ordered_json to_json() const;
  /// Throws OptionError naming the field ("braking.deceleration_g", "full_car.warp_limit", ...).
  void validate() const;
};

/// The full-car output J measures (docs/MODEL.md §5.8): the half-car objective `output` taken
/// at the bump's corner (F_R -> F_<corner>, F_tR -> F_t<corner>, Delta_R -> Delta_<corner>), or
/// zdd_s. Throws OptionError ("cost.output") for any other output.
runtime::full_car::Output full_car_objective_output(runtime::half_car::Output output,
                                                    runtime::full_car::Corner corner);

/// The half-car cost options the full car's study takes: their own validate() (the road needs
/// the RMS norm), and an output full_car_objective_output() knows. J is that output over the
/// bump at the bump's corner, or its stationary RMS on the four-wheel ISO road (cost.ride
/// kRoughRoad, full_car_road_rms). Throws OptionError naming the field.
void check_full_car_cost_options(const runtime::CostOptions& cost);

/// One full-car point's cost and constraints (SI units, angles in rad).
struct FullCarDesignCost {
  bool ok = false;
  std::string message;     ///< why not ok (unstable, non-finite, singular)
  double J = 0.0;          ///< the objective's peak or RMS (SI units: N, m or m/s^2)
  double force_max = 0.0;  ///< max_t of J's output over the bump (on the road: its RMS)
  double force_min = 0.0;  ///< min_t of the same (on the road: -RMS)
  double roll_max = 0.0;   ///< max_t theta over the fishhook (rad)
  double roll_min = 0.0;   ///< min_t theta
  double pitch_max = 0.0;  ///< max_t phi over braking (rad)
  double pitch_min = 0.0;  ///< min_t phi (braking pitches the nose down: phi < 0)
  double warp = 0.0;       ///< static warp stiffness (N/m, docs/MODEL.md §3.8)
  double peak_roll() const { return roll_max > -roll_min ? roll_max : -roll_min; }
  double peak_pitch() const { return pitch_max > -pitch_min ? pitch_max : -pitch_min; }
};

/// Binds the full car and its three time-domain load cases once (input samples and hold
/// coefficients, as DesignEvaluator does) and evaluates state spaces. Thread-safe when each
/// thread passes its own workspace.
class FullCarDesignEvaluator {
 public:
  /// The full car is runtime::FullCarParameters::with_front_axle(vehicle): its front axle is the
  /// half-car's. Throws ParameterError / OptionError for invalid parameters or options.
  FullCarDesignEvaluator(const runtime::VehicleParameters& vehicle,
                         const runtime::CostOptions& cost, const FullCarCostOptions& options);

  const FullCarCostOptions& options() const { return options_; }
  const runtime::FullCarParameters& car() const { return car_; }

  /// The layout's pipelines with the branch G at every accumulator branch and the vehicle's
  /// damper valves R_u, R_l at the chambers. Throws ModelError for an invalid branch.
  std::vector<runtime::FullCarPipeline> pipelines(const runtime::BranchOperator& G) const;
  /// The full car's state space with those pipelines, from the generated closed form
  /// (runtime::full_car_state_space, docs/MODEL.md §3.10; the same model as
  /// full_car_port_state_space of pipelines(G)).
  runtime::StateSpace state_space(const runtime::BranchOperator& G) const;
  /// The full car's state space of `model` at `bound` (its parameters() order): a branch model's
  /// branch in the layout's pipelines, a full-car host's port model (issue 17, docs/MODEL.md
  /// §3.9) its own pipelines, the layout option then unused. Throws ModelError for a half-car
  /// host's port model or an invalid pipeline.
  runtime::StateSpace state_space(const runtime::NetworkModel& model,
                                  const runtime::VehicleParameters& vehicle,
                                  const std::vector<double>& bound) const;

  /// Cost and constraints of ss (a full-car state space, state_space()'s) with its sorted poles
  /// (runtime::poles): not ok, with the reason, when ss is unstable or a response is not
  /// finite.
  FullCarDesignCost evaluate(const runtime::StateSpace& ss, const Eigen::VectorXcd& sorted_poles,
                             runtime::ChannelWorkspace& workspace) const;

 private:
  runtime::FullCarParameters car_;
  double R_u_ = 0.0, R_l_ = 0.0;
  runtime::CostOptions cost_;
  FullCarCostOptions options_;
  runtime::ChannelInput bump_input_, roll_input_, pitch_input_;
};

/// The static warp stiffness of a full-car state space (docs/MODEL.md §3.8): the FL tyre's
/// force per metre of road warp (FL and RR up, FR and RL down), from the DC gain D - C A^-1 B.
/// NaN when A is singular.
double static_warp_stiffness(const runtime::StateSpace& ss);

}  // namespace hisnet::optimization
