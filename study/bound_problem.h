#pragma once
/// \file
/// The passive bound's problem for one family (study/passive_bound.h): x = (the family's
/// parameters carried as v = e^(1 + u), C_A), the impedance Z_N of the parameters in series with
/// C_A at both accumulator inlets, and the study's scaled cost and constraints (as
/// DesignProblem: f = J / J_ref with its two smooth parts, g = the two roll extremes against
/// theta_ref), with gradients. Not thread-safe (it owns the workspaces).

#include <cmath>
#include <span>
#include <vector>

#include "runtime/models/passive_impedance.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/sensitivity_channel.h"
#include "runtime/numerics/state_space.h"
#include "runtime/numerics/state_space_derivative.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/point_cost.h"
#include "study/design_study.h"

namespace hisnet::study {

/// The optimiser works on positive values in log space; a parameter u in [-1, 1] is carried as
/// v = e^(1 + u) in [1, e^2], whose log-normalised coordinate (u + 1) / 2 is linear in u.
inline double carried(double u) { return std::exp(1.0 + u); }
inline double uncarried(double v) { return std::log(v) - 1.0; }

class BoundProblem {
 public:
  BoundProblem(const runtime::PassiveImpedanceFamily& family, const DesignReport& design,
               const optimization::DesignEvaluator& evaluator, double J_ref, double theta_ref);

  /// The cost at x in SI units (not ok, with the reason, where it cannot be evaluated).
  optimization::PointCost cost(std::span<const double> x);
  /// The scaled problem at x.
  optimization::Evaluation evaluate(std::span<const double> x);
  /// The same with its gradient in x: the simulation's exact adjoint gradients
  /// (runtime/vehicle/half_car_sensitivity.h) of the branch coefficients, whose derivatives in
  /// the parameters are central differences of the cheap polynomial map u -> (P, Q) (rounding
  /// and truncation near 1e-9 of the coefficients), exact in C_A.
  optimization::Evaluation evaluate_with_gradient(std::span<const double> x);

 private:
  const runtime::PassiveImpedanceFamily& family_;
  const DesignReport& design_;
  const optimization::DesignEvaluator& evaluator_;
  double J_ref_, theta_ref_;
  runtime::StateSpace ss_;
  std::vector<runtime::StateSpaceDerivative> dss_;
  runtime::ChannelWorkspace workspace_;
  runtime::SensitivityWorkspace sensitivity_;
};

}  // namespace hisnet::study
