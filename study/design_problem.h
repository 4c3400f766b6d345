#pragma once
/// \file
/// One candidate's optimisation problem in the network-level study (docs/DESIGN.md, "The problem
/// for one candidate"): its variables (bounds by parameter kind, units), and the cost and
/// constraints the optimiser sees, scaled to O(1) by the benchmark's J and peak roll:
///   f = J / J_ref (with the peak norm also as its two smooth parts max F_R, -min F_R),
///   g1 = (max theta - theta_ref) / theta_ref <= 0,  g2 = (-min theta - theta_ref) / theta_ref <=
///   0,
/// with their exact gradients when the model has a branch Jacobian (docs/MODEL.md §10.1).
/// Not thread-safe (it owns the evaluation workspaces): one per optimisation.

#include <span>
#include <string>
#include <vector>

#include "runtime/models/network_model.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/point_cost.h"
#include "runtime/vehicle/parameters.h"
#include "study/design_options.h"

namespace hisnet::study {

/// The full car's constraint references (docs/MODEL.md §5.8): the benchmark's peak |phi| in
/// braking (rad) and the warp stiffness limit (N/m: the benchmark's static warp stiffness times
/// FullCarCostOptions::warp_limit). Both > 0 in the full car's study.
struct FullCarReferences {
  double pitch = 0.0;
  double warp = 0.0;
};

/// The study's scaled cost and constraints of one evaluated point (the formulas above): not ok,
/// with its message, when the point is not. peak: f also as its two smooth parts (the peak
/// norm). Shared by every problem built on the study's cost (study/bound_problem.h). A full-car
/// point (c.full_car) has three more constraints, after g2, against `full_car`:
///   g3 = (max phi - phi_ref) / phi_ref, g4 = (-min phi - phi_ref) / phi_ref,
///   g5 = (warp - warp_ref) / warp_ref, each <= 0.
optimization::Evaluation scaled_evaluation(const optimization::PointCost& c, double J_ref,
                                           double theta_ref, bool peak,
                                           const FullCarReferences& full_car = {});
/// The same with the gradients (Evaluation::df or df_parts, dg, dg_extra) from c's.
optimization::Evaluation scaled_evaluation(const optimization::PointCostGradient& c, double J_ref,
                                           double theta_ref, bool peak);

class DesignProblem {
 public:
  /// J_ref (N) and theta_ref (rad) > 0: the un-optimised benchmark's; full_car: its pitch and
  /// warp references when the evaluator is the full car's.
  DesignProblem(const runtime::NetworkModel& model, std::vector<optimization::Variable> variables,
                const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                const optimization::DesignEvaluator& evaluator, double J_ref, double theta_ref,
                FullCarReferences full_car = {});

  const std::vector<optimization::Variable>& variables() const { return variables_; }
  /// SI unit of each variable, by its kind ("Pa s/m^3", "kg/m^4", "m^3/Pa").
  std::vector<std::string> units() const;
  /// 2 for the peak norm (f as the max of two smooth parts), else 0.
  int objective_parts() const { return peak_ ? 2 : 0; }
  /// Extra constraints beyond g on the half car: 1 (g2).
  static constexpr int kExtraConstraints = 1;
  /// Extra constraints beyond g of this problem: 1 (g2), or 4 on the full car (g2 .. g5).
  int extra_constraints() const { return evaluator_.full_car() ? 4 : kExtraConstraints; }
  /// Exact gradients: a model with a branch Jacobian, on the half car.
  bool has_gradient() const {
    return model_.has_branch_jacobian() && evaluator_.full_car() == nullptr;
  }

  /// The scaled cost and constraints at x (physical values, variable order); not ok, with the
  /// reason, at points that cannot be evaluated (optimization::evaluate_point).
  optimization::Evaluation evaluate(std::span<const double> x);
  /// The same with the gradients in x (Evaluation::df / df_parts, dg, dg_extra).
  optimization::Evaluation evaluate_with_gradient(std::span<const double> x);
  /// The unscaled cost at x, in SI units.
  optimization::PointCost cost(const std::vector<double>& x);

 private:
  const runtime::NetworkModel& model_;
  std::vector<optimization::Variable> variables_;
  const runtime::VehicleParameters& vehicle_;
  const optimization::DesignEvaluator& evaluator_;
  double max_pole_magnitude_;
  double J_ref_, theta_ref_;
  FullCarReferences full_car_;
  bool peak_;
  std::vector<double> bound_;
  runtime::ChannelWorkspace workspace_;
  runtime::SensitivityWorkspace sensitivity_;
};

}  // namespace hisnet::study
