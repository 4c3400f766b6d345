#include "study/design_problem.h"

#include "network/errors.h"

namespace hisnet::study {

using optimization::Evaluation;

DesignProblem::DesignProblem(const runtime::NetworkModel& model,
                             std::vector<optimization::Variable> variables,
                             const runtime::VehicleParameters& vehicle,
                             const DesignOptions& options,
                             const optimization::DesignEvaluator& evaluator, double J_ref,
                             double theta_ref, FullCarReferences full_car)
    : model_(model),
      variables_(std::move(variables)),
      vehicle_(vehicle),
      evaluator_(evaluator),
      max_pole_magnitude_(options.max_pole_magnitude),
      J_ref_(J_ref),
      theta_ref_(theta_ref),
      full_car_(full_car),
      peak_(options.cost.norm == runtime::CostNorm::kPeak),
      bound_(variables_.size()) {}

std::vector<std::string> DesignProblem::units() const {
  std::vector<std::string> out;
  for (const auto& v : variables_) out.push_back(parameter_unit(parameter_kind(v.name)));
  return out;
}

optimization::PointCost DesignProblem::cost(const std::vector<double>& x) {
  return optimization::evaluate_point(model_, vehicle_, evaluator_, x, workspace_,
                                      max_pole_magnitude_);
}

Evaluation scaled_evaluation(const optimization::PointCost& c, double J_ref, double theta_ref,
                             bool peak, const FullCarReferences& full_car) {
  if (!c.ok) return Evaluation{0.0, 0.0, false, c.message};
  // Scaled to O(1); the signs are exact (no rounding of a ratio near 1). peak |theta| <=
  // theta_ref is split into its two smooth parts, max theta and -min theta.
  Evaluation e{c.J / J_ref,
               (c.roll_max - theta_ref) / theta_ref,
               true,
               "",
               {(-c.roll_min - theta_ref) / theta_ref}};
  // The peak cost max(max F_R, -min F_R) as its two smooth parts (epigraph local search).
  if (peak) e.f_parts = {c.force_max / J_ref, -c.force_min / J_ref};
  if (c.full_car) {
    if (!(full_car.pitch > 0) || !(full_car.warp > 0)) {
      throw InternalError("a full-car point scaled without the pitch and warp references");
    }
    // Pitch in braking as its two smooth parts, as the roll; warp stiffness no higher.
    e.g_extra.push_back((c.pitch_max - full_car.pitch) / full_car.pitch);
    e.g_extra.push_back((-c.pitch_min - full_car.pitch) / full_car.pitch);
    e.g_extra.push_back((c.warp - full_car.warp) / full_car.warp);
  }
  return e;
}

Evaluation scaled_evaluation(const optimization::PointCostGradient& c, double J_ref,
                             double theta_ref, bool peak) {
  Evaluation e = scaled_evaluation(c.cost, J_ref, theta_ref, peak);
  if (!e.ok) return e;
  const auto row = [](const Eigen::VectorXd& d, double scale) {
    std::vector<double> out(static_cast<std::size_t>(d.size()));
    for (Eigen::Index i = 0; i < d.size(); ++i) out[static_cast<std::size_t>(i)] = scale * d(i);
    return out;
  };
  // The gradients of the same scaled functions (docs/MODEL.md §10.1).
  e.dg = row(c.d_roll_max, 1.0 / theta_ref);
  e.dg_extra = {row(c.d_roll_min, -1.0 / theta_ref)};
  if (peak) {
    e.df_parts = {row(c.d_force_max, 1.0 / J_ref), row(c.d_force_min, -1.0 / J_ref)};
  } else {
    e.df = row(c.d_J, 1.0 / J_ref);
  }
  return e;
}

Evaluation DesignProblem::evaluate(std::span<const double> x) {
  bound_.assign(x.begin(), x.end());
  return scaled_evaluation(cost(bound_), J_ref_, theta_ref_, peak_, full_car_);
}

Evaluation DesignProblem::evaluate_with_gradient(std::span<const double> x) {
  bound_.assign(x.begin(), x.end());
  return scaled_evaluation(
      optimization::evaluate_point_with_gradient(model_, vehicle_, evaluator_, bound_, sensitivity_,
                                                 max_pole_magnitude_),
      J_ref_, theta_ref_, peak_);
}

}  // namespace hisnet::study
