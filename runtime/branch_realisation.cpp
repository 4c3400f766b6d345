#include "runtime/branch_realisation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace hisnet::runtime {
namespace {

// omega_0 = |q_k/q_n|^(1/(n-k)) for the lowest nonzero q_k: the geometric mean of the root
// magnitudes when q_0 != 0, so the scaled monic denominator has unit constant term.
double frequency_scale(const Polynomial& q) {
  const std::size_t n = q.size() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    if (q[k] != 0.0) {
      return std::pow(std::abs(q[k] / q[n]), 1.0 / static_cast<double>(n - k));
    }
  }
  return 1.0;
}

}  // namespace

BranchRealisation realise_branch_remainder(const BranchSplit& split) {
  const Polynomial& remainder = split.remainder;
  const Polynomial& denominator = split.denominator;
  if (denominator.empty() || denominator.back() == 0.0) {
    throw std::invalid_argument("realise_branch_remainder: denominator's leading coefficient is 0");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(denominator.size()) - 1;
  if (static_cast<Eigen::Index>(trimmed(remainder).size()) > n) {
    throw std::invalid_argument("realise_branch_remainder: remainder is not strictly proper");
  }
  BranchRealisation out;
  out.A.resize(0, 0);
  out.B.resize(0);
  out.C.resize(0);
  if (n == 0) return out;

  const double w0 = frequency_scale(denominator);
  out.frequency_scale = w0;
  const double qn = denominator[static_cast<std::size_t>(n)];
  // Scaled monic denominator sigma^n + sum alpha_k sigma^k and numerator sum beta_k sigma^k.
  Eigen::VectorXd alpha(n), beta = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double factor = std::pow(w0, static_cast<double>(k - n)) / qn;
    alpha(k) = denominator[static_cast<std::size_t>(k)] * factor;
    if (static_cast<std::size_t>(k) < remainder.size()) {
      beta(k) = remainder[static_cast<std::size_t>(k)] * factor;
    }
  }
  // A numerically zero remainder (e.g. P an exact multiple of Q up to rounding): no states.
  const double polynomial_part =
      std::abs(split.g0) + std::abs(split.g1) * w0 + std::abs(split.g2) * w0 * w0;
  const double gain_scale = std::max(beta.cwiseAbs().maxCoeff(), polynomial_part);
  if (beta.cwiseAbs().maxCoeff() <= 1e-13 * gain_scale || beta.isZero(0.0)) return out;

  // Observable companion form: subdiagonal ones, last column -alpha, C = e_n^T, B = beta.
  Eigen::MatrixXd Ao = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 1; i < n; ++i) Ao(i, i - 1) = 1.0;
  Ao.col(n - 1) = -alpha;
  Eigen::RowVectorXd Co = Eigen::RowVectorXd::Zero(n);
  Co(n - 1) = 1.0;

  // Arnoldi with re-orthogonalisation: orthonormal basis V of the controllable subspace.
  const double a_norm = std::max(1.0, Ao.norm());
  std::vector<Eigen::VectorXd> basis;
  Eigen::VectorXd v = beta / beta.norm();
  while (static_cast<Eigen::Index>(basis.size()) < n) {
    basis.push_back(v);
    Eigen::VectorXd w = Ao * v;
    for (int pass = 0; pass < 2; ++pass) {
      for (const auto& b : basis) w -= b.dot(w) * b;
    }
    if (w.norm() <= 1e-10 * a_norm) break;
    v = w / w.norm();
  }
  const Eigen::Index r = static_cast<Eigen::Index>(basis.size());
  Eigen::MatrixXd V(n, r);
  for (Eigen::Index j = 0; j < r; ++j) V.col(j) = basis[static_cast<std::size_t>(j)];

  // Back to s: eta' = w0 (V^T Ao V) eta + w0 V^T beta xi, p = Co V eta.
  out.A = w0 * (V.transpose() * Ao * V);
  out.B = w0 * (V.transpose() * beta);
  out.C = Co * V;
  return out;
}

}  // namespace hisnet::runtime
