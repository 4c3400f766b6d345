// The passive bound's problem for one family (bound_problem.h).
#include "study/bound_problem.h"

#include "study/design_problem.h"

#include "runtime/errors.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/half_car_sensitivity.h"

namespace hisnet::study {

using optimization::Evaluation;
using optimization::PointCost;
using runtime::PassiveImpedanceFamily;
using runtime::PassiveRealisation;

BoundProblem::BoundProblem(const PassiveImpedanceFamily& family, const DesignReport& design,
                           const optimization::DesignEvaluator& evaluator, double J_ref,
                           double theta_ref)
    : family_(family),
      design_(design),
      evaluator_(evaluator),
      J_ref_(J_ref),
      theta_ref_(theta_ref) {}

PointCost BoundProblem::cost(std::span<const double> x) {
  const std::size_t p = static_cast<std::size_t>(family_.parameter_count());
  std::vector<double> u(p);
  for (std::size_t i = 0; i < p; ++i) u[i] = uncarried(x[i]);
  const PassiveRealisation r = family_.realise(u);
  const runtime::ImpedancePolynomials z = runtime::impedance_polynomials(r);
  try {
    const runtime::BranchOperator G = runtime::branch_from_network_impedance(z.num, z.den, x[p]);
    runtime::half_car_state_space(design_.vehicle, G, G, ss_);
  } catch (const runtime::ModelError& e) {
    PointCost c;
    c.message = std::string("invalid model: ") + e.what();
    return c;
  }
  return optimization::evaluate_state_space(ss_, evaluator_, workspace_,
                                            design_.options.max_pole_magnitude);
}

Evaluation BoundProblem::evaluate_with_gradient(std::span<const double> x) {
  const std::size_t p = static_cast<std::size_t>(family_.parameter_count());
  std::vector<double> u(p);
  for (std::size_t i = 0; i < p; ++i) u[i] = uncarried(x[i]);
  const double C_A = x[p];
  const auto coefficients = [&](const std::vector<double>& at, runtime::Polynomial& P,
                                runtime::Polynomial& Q) {
    const runtime::ImpedancePolynomials z = runtime::impedance_polynomials(family_.realise(at));
    runtime::Polynomial s_num(z.num.size() + 1, 0.0);
    for (std::size_t i = 0; i < z.num.size(); ++i) s_num[i + 1] = z.num[i];
    P = runtime::add(runtime::scaled(s_num, C_A), z.den);
    Q = runtime::scaled(z.den, C_A);
    return z;
  };
  runtime::Polynomial P, Q;
  const runtime::ImpedancePolynomials z = coefficients(u, P, Q);
  const runtime::BranchOperator G{runtime::trimmed(P), runtime::trimmed(Q)};
  std::vector<runtime::BranchOperatorDerivative> d(p + 1);
  const auto fit = [&](runtime::Polynomial v, std::size_t n) {
    v.resize(n, 0.0);
    return v;
  };
  constexpr double h = 1e-6;
  for (std::size_t k = 0; k < p; ++k) {
    std::vector<double> up = u, um = u;
    up[k] += h;
    um[k] -= h;
    runtime::Polynomial Pp, Qp, Pm, Qm;
    coefficients(up, Pp, Qp);
    coefficients(um, Pm, Qm);
    // d/dx_k = d/du_k du_k/dx_k, x_k = e^(1 + u_k).
    const double chain = 1.0 / (2.0 * h * x[k]);
    d[k].P = fit(runtime::scaled(runtime::add(Pp, runtime::scaled(Pm, -1.0)), chain), G.P.size());
    d[k].Q = fit(runtime::scaled(runtime::add(Qp, runtime::scaled(Qm, -1.0)), chain), G.Q.size());
  }
  runtime::Polynomial s_num(z.num.size() + 1, 0.0);
  for (std::size_t i = 0; i < z.num.size(); ++i) s_num[i + 1] = z.num[i];
  d[p].P = fit(s_num, G.P.size());
  d[p].Q = fit(z.den, G.Q.size());
  optimization::PointCostGradient c;
  try {
    runtime::half_car_state_space_with_derivatives(design_.vehicle, G, d, G, d, ss_, dss_);
    c = optimization::evaluate_state_space_with_gradient(ss_, dss_, evaluator_, sensitivity_,
                                                         design_.options.max_pole_magnitude);
  } catch (const runtime::ModelError& e) {
    return Evaluation{0.0, 0.0, false, std::string("invalid model: ") + e.what()};
  }
  return scaled_evaluation(c, J_ref_, theta_ref_,
                           design_.options.cost.norm == runtime::CostNorm::kPeak);
}

Evaluation BoundProblem::evaluate(std::span<const double> x) {
  return scaled_evaluation(cost(x), J_ref_, theta_ref_,
                           design_.options.cost.norm == runtime::CostNorm::kPeak);
}

}  // namespace hisnet::study
