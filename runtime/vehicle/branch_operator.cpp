#include "runtime/vehicle/branch_operator.h"

#include <cmath>
#include <cstddef>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {
namespace {

void require_finite(const Polynomial& p, std::string_view label, std::string_view which) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i])) {
      throw ModelError(std::string(label) + ": coefficient " + std::string(which) + "[" +
                       std::to_string(i) + "] = " + format_number(p[i]) + " is not finite");
    }
  }
}

}  // namespace

void validate_branch(const BranchOperator& g, std::string_view label) {
  const std::string prefix(label);
  if (g.P.empty()) throw ModelError(prefix + ": numerator P has no coefficients");
  if (g.Q.empty()) throw ModelError(prefix + ": denominator Q has no coefficients");
  require_finite(g.P, label, "P");
  require_finite(g.Q, label, "Q");
  if (g.Q.back() == 0.0) {
    throw ModelError(prefix + ": leading coefficient Q[" + std::to_string(g.Q.size() - 1) +
                     "] of the denominator is 0; drop trailing zeros or fix the coefficient");
  }
  const int dp = degree(g.P);
  const int dq = static_cast<int>(g.Q.size()) - 1;
  if (dp > dq + 2) {
    throw ModelError(prefix + ": deg P = " + std::to_string(dp) +
                     " exceeds deg Q + 2 = " + std::to_string(dq + 2) +
                     "; G(s) = P/Q may be improper by at most s^2 (an inertance adds mass)");
  }
}

BranchSplit split_branch(const BranchOperator& g, std::string_view label) {
  validate_branch(g, label);
  const int n = static_cast<int>(g.Q.size()) - 1;  // Q's leading coefficient is nonzero
  if (n > kMaxBranchOrder) {
    throw ModelError(std::string(label) + ": deg Q = " + std::to_string(n) +
                     " exceeds the largest branch order the state space realises (" +
                     std::to_string(kMaxBranchOrder) + ")");
  }
  // Long division P = (g2 s^2 + g1 s + g0) Q + remainder, in place (deg P <= n + 2).
  double work[kMaxBranchOrder + 3] = {};
  const int dp = degree(g.P);
  for (int k = 0; k <= dp; ++k) work[k] = g.P[static_cast<std::size_t>(k)];
  double quotient[3] = {0.0, 0.0, 0.0};
  const double lead = g.Q[static_cast<std::size_t>(n)];
  for (int k = dp - n; k >= 0; --k) {
    const double q = work[k + n] / lead;
    quotient[k] = q;
    for (int j = 0; j <= n; ++j) work[k + j] -= q * g.Q[static_cast<std::size_t>(j)];
    work[k + n] = 0.0;  // exact by construction
  }
  BranchSplit split;
  split.g0 = quotient[0];
  split.g1 = quotient[1];
  split.g2 = quotient[2];
  split.remainder.resize(n);
  split.denominator.resize(n + 1);
  for (int k = 0; k < n; ++k) split.remainder(k) = work[k];
  for (int k = 0; k <= n; ++k) split.denominator(k) = g.Q[static_cast<std::size_t>(k)];
  return split;
}

std::complex<double> evaluate_branch(const BranchOperator& g, std::complex<double> s) {
  return evaluate(g.P, s) / evaluate(g.Q, s);
}

BranchOperator benchmark_branch(const VehicleParameters& p) {
  return BranchOperator{{1.0 / p.C_A, p.R_a}, {1.0}};
}

BranchOperator branch_from_network_impedance(const Polynomial& num, const Polynomial& den,
                                             double C_A) {
  Polynomial s_num(num.size() + 1, 0.0);  // s * num
  for (std::size_t i = 0; i < num.size(); ++i) s_num[i + 1] = num[i];
  return BranchOperator{trimmed(add(scaled(s_num, C_A), den)), trimmed(scaled(den, C_A))};
}

}  // namespace hisnet::runtime
