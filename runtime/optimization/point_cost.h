#pragma once
/// \file
/// The design cost of one bound model point (docs/MODEL.md §5, §10.1): the network model's state
/// space at the point, run through the design evaluator's load cases, with the checks that
/// refuse unreliable points. The evaluator every network-level study is built on.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "runtime/models/network_model.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/sensitivity_channel.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::optimization {

/// The cost and constraint of one bound model point (physical units).
struct PointCost {
  bool ok = false;
  std::string message;  ///< why not ok (unstable, non-finite, invalid model)
  double J = 0.0;
  double force_max = 0.0;  ///< max_t F_R (N)
  double force_min = 0.0;  ///< min_t F_R (N)
  double roll_max = 0.0;   ///< max_t theta (rad)
  double roll_min = 0.0;   ///< min_t theta (rad)
  double peak_roll = 0.0;  ///< max |theta| (rad)
  /// A point of the full car's study (DesignEvaluator::full_car()): J and force_* are the strut
  /// force's at the bump's corner, and the fields below are set.
  bool full_car = false;
  double pitch_max = 0.0;   ///< max_t phi over braking (rad)
  double pitch_min = 0.0;   ///< min_t phi (rad)
  double peak_pitch = 0.0;  ///< max |phi| (rad)
  double warp = 0.0;        ///< static warp stiffness (N/m)
};

/// Not ok when the model is invalid, unstable, not finite, or has a pole faster than
/// max_pole_magnitude (rad/s; infinity disables the check). With a full-car evaluator
/// (DesignEvaluator::full_car()) the model's branch G(s) goes into the full car's pipelines
/// and the point is the full car's (a port model, which has no branch, is then not ok).
PointCost evaluate_point(const runtime::NetworkModel& model,
                         const runtime::VehicleParameters& vehicle,
                         const DesignEvaluator& evaluator, const std::vector<double>& bound,
                         runtime::ChannelWorkspace& workspace, double max_pole_magnitude);

/// The same checks and cost for a state space built by the caller (e.g. from a branch operator
/// of no network: study/passive_bound.h).
PointCost evaluate_state_space(const runtime::StateSpace& ss, const DesignEvaluator& evaluator,
                               runtime::ChannelWorkspace& workspace, double max_pole_magnitude);

/// A point's cost with its exact gradient with respect to the bound values (d/d bound_j, model
/// parameter order; docs/MODEL.md §10.1). Empty gradients unless cost.ok.
struct PointCostGradient {
  PointCost cost;
  Eigen::VectorXd d_J, d_force_max, d_force_min, d_roll_max, d_roll_min;
};

/// The same as evaluate_point, with the gradient from the model's exact state-space derivatives
/// (runtime::NetworkModel::state_space_with_derivatives) carried through the simulation
/// (DesignEvaluator::evaluate_with_gradient). Not ok, with a message, for a model without a
/// branch Jacobian, and on the full car (which has no exact derivatives yet: its study runs
/// derivative-free).
PointCostGradient evaluate_point_with_gradient(const runtime::NetworkModel& model,
                                               const runtime::VehicleParameters& vehicle,
                                               const DesignEvaluator& evaluator,
                                               const std::vector<double>& bound,
                                               runtime::SensitivityWorkspace& workspace,
                                               double max_pole_magnitude);

/// The same for a state space and its derivatives built by the caller
/// (runtime::half_car_state_space_with_derivatives; e.g. study/passive_bound.h).
PointCostGradient evaluate_state_space_with_gradient(
    const runtime::StateSpace& ss, const std::vector<runtime::StateSpaceDerivative>& dss,
    const DesignEvaluator& evaluator, runtime::SensitivityWorkspace& workspace,
    double max_pole_magnitude);

}  // namespace hisnet::optimization
