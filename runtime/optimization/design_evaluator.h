#pragma once
/// \file
/// The design study's cost and constraints for one state space (docs/MODEL.md §5): J from the
/// bump's total right strut force F_R (peak or RMS; or another output, or its stationary RMS on
/// the rough road, §5.6), and the *signed* extremes of the roll angle
/// over the fishhook. The roll constraint peak |theta| <= theta_ref is the max of two smooth
/// functions, max_t theta and -min_t theta; its kink (where the two extremes trade places) is
/// typically where the optimum sits, so the optimiser gets the two smooth constraints
/// separately (runtime::CostEvaluator reports only peak |theta|).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/sensitivity_channel.h"
#include "runtime/numerics/state_space.h"
#include "runtime/numerics/state_space_derivative.h"
#include "runtime/optimization/full_car_design_evaluator.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::optimization {

struct DesignCost {
  bool ok = false;
  std::string message;  ///< why not ok (unstable, non-finite)
  double J = 0.0;       ///< in the objective output's unit (N for F_R, the default)
  /// max_t of the objective output over the bump (F_R unless CostOptions::output says
  /// otherwise); J = max(force_max, -force_min) for the peak norm. On the rough road +-J.
  double force_max = 0.0;
  double force_min = 0.0;  ///< min_t of the same
  double roll_max = 0.0;   ///< max_t theta (rad)
  double roll_min = 0.0;   ///< min_t theta (rad)

  double peak_roll() const { return roll_max > -roll_min ? roll_max : -roll_min; }
};

/// DesignCost and its gradient with respect to n_p parameters (docs/MODEL.md §10.1). Each
/// d_* has n_p entries when cost.ok, none otherwise. The gradient of an extremum is that of the
/// candidate that attains it (a one-sided limit at a sample, or an inter-sample stationary
/// point); where two candidates tie it is the gradient of the one kept, i.e. one one-sided
/// derivative of a kink, not a subgradient.
struct DesignCostGradient {
  DesignCost cost;
  Eigen::VectorXd d_J;  ///< peak norm: d_force_max or -d_force_min, whichever branch J is
  Eigen::VectorXd d_force_max, d_force_min, d_roll_max, d_roll_min;

  /// d peak_roll/dp: d_roll_max or -d_roll_min, whichever branch cost.peak_roll() is.
  Eigen::VectorXd d_peak_roll() const {
    return cost.roll_max > -cost.roll_min ? d_roll_max : Eigen::VectorXd(-d_roll_min);
  }
};

/// How evaluate_with_gradient() carries the parameter derivatives through the step loop (the
/// gradients agree to rounding; tests/runtime/adjoint_channel_test.cpp).
enum class GradientMethod {
  /// Forward for the state, then one backward (adjoint) pass per extremum from its sample down
  /// (runtime/numerics/adjoint_channel.h): n^2 per step plus 2 n^2 per step before each
  /// extremum, whatever the number of parameters. The default; the bump's RMS cost, whose
  /// gradient needs every sample, always takes kForward (its roll channel too; on the rough
  /// road, where J is a Lyapunov solve, the roll channel keeps the adjoint).
  kAdjoint,
  /// Forward sensitivities x_i stepped with x ((1 + 2 n_p) n^2 per step).
  kForward,
};

/// Binds the bump and fishhook once (as runtime::CostEvaluator does) and evaluates models.
/// Thread-safe when each thread passes its own workspace.
class DesignEvaluator {
 public:
  DesignEvaluator(const runtime::VehicleParameters& vehicle, const runtime::CostOptions& options);
  /// The full-car study's evaluator (docs/MODEL.md §5.8): evaluate_point then builds the full
  /// car with the candidate's branch in the layout's pipelines and evaluates it with
  /// full_car(); the half-car evaluate() stays available. Throws as FullCarDesignEvaluator.
  DesignEvaluator(const runtime::VehicleParameters& vehicle, const runtime::CostOptions& options,
                  const FullCarCostOptions& full_car);

  /// The full car's evaluator, or nullptr for the half car's study.
  const FullCarDesignEvaluator* full_car() const { return full_car_.get(); }

  const runtime::CostOptions& options() const { return options_; }
  GradientMethod gradient_method() const { return gradient_method_; }
  void set_gradient_method(GradientMethod method) { gradient_method_ = method; }
  DesignCost evaluate(const runtime::StateSpace& ss, runtime::ChannelWorkspace& workspace) const;
  /// The same with the poles of ss already computed (runtime::poles), as the design loop has
  /// them for its pole-magnitude check.
  DesignCost evaluate(const runtime::StateSpace& ss, const Eigen::VectorXcd& sorted_poles,
                      runtime::ChannelWorkspace& workspace) const;

  /// evaluate() and the gradient with respect to the parameters whose state-space derivatives
  /// are given (in the realisation of ss). The values equal evaluate()'s to rounding (the same
  /// discretisation and step arithmetic). Throws ModelError when a derivative's shape differs.
  DesignCostGradient evaluate_with_gradient(
      const runtime::StateSpace& ss, const std::vector<runtime::StateSpaceDerivative>& derivatives,
      runtime::SensitivityWorkspace& workspace) const;
  DesignCostGradient evaluate_with_gradient(
      const runtime::StateSpace& ss, const std::vector<runtime::StateSpaceDerivative>& derivatives,
      const Eigen::VectorXcd& sorted_poles, runtime::SensitivityWorkspace& workspace) const;

 private:
  runtime::CostOptions options_;
  GradientMethod gradient_method_ = GradientMethod::kAdjoint;
  runtime::ChannelInput bump_input_;
  runtime::ChannelInput roll_input_;
  runtime::TrackFilter road_filter_;                        ///< RideCase::kRoughRoad only
  std::shared_ptr<const FullCarDesignEvaluator> full_car_;  ///< the full car's study only
};

}  // namespace hisnet::optimization
