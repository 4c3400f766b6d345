#include "runtime/vehicle/branch_realisation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace hisnet::runtime {
namespace {

using SmallMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBranchOrder, kMaxBranchOrder>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBranchOrder, 1>;

// omega_0 = |q_k/q_n|^(1/(n-k)) for the lowest nonzero q_k: the geometric mean of the root
// magnitudes when q_0 != 0, so the scaled monic denominator has unit constant term.
double frequency_scale(const BranchCoefficients& q) {
  const Eigen::Index n = q.size() - 1;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (q(k) != 0.0) {
      const double ratio = std::abs(q(k) / q(n));
      const Eigen::Index m = n - k;
      return m == 1 ? ratio : m == 2 ? std::sqrt(ratio) : std::pow(ratio, 1.0 / double(m));
    }
  }
  return 1.0;
}

// The Arnoldi reduction below unrolled for n = 1, 2 (every branch of one R, one I and one C):
// the same basis v1 = beta/|beta|, v2 = the normalised part of Ao v1 orthogonal to v1, and the
// same rank test, without loops over dynamic sizes. Ao = [[0, -a0], [1, -a1]] for n = 2.
void realise_small(const SmallVector& alpha, const SmallVector& beta, double w0,
                   BranchRealisation& out) {
  const double beta_norm = beta.norm();
  if (alpha.size() == 1) {
    out.A.setConstant(1, 1, -w0 * alpha(0));
    out.B.setConstant(1, w0 * beta_norm);
    out.C.setConstant(1, beta(0) / beta_norm);
    return;
  }
  const double a0 = alpha(0), a1 = alpha(1);
  const double v1[2] = {beta(0) / beta_norm, beta(1) / beta_norm};
  const double av1[2] = {-a0 * v1[1], v1[0] - a1 * v1[1]};  // Ao v1
  double w[2] = {av1[0], av1[1]};
  for (int pass = 0; pass < 2; ++pass) {
    const double dot = v1[0] * w[0] + v1[1] * w[1];
    w[0] -= dot * v1[0];
    w[1] -= dot * v1[1];
  }
  const double a_norm = std::max(1.0, std::sqrt(1.0 + a0 * a0 + a1 * a1));
  const double w_norm = std::hypot(w[0], w[1]);
  const double v1_a_v1 = v1[0] * av1[0] + v1[1] * av1[1];
  if (w_norm <= 1e-10 * a_norm) {  // beta is an eigenvector: a cancelled factor, one state
    out.A.setConstant(1, 1, w0 * v1_a_v1);
    out.B.setConstant(1, w0 * beta_norm);
    out.C.setConstant(1, v1[1]);
    return;
  }
  const double v2[2] = {w[0] / w_norm, w[1] / w_norm};
  const double av2[2] = {-a0 * v2[1], v2[0] - a1 * v2[1]};  // Ao v2
  out.A.resize(2, 2);
  out.A << w0 * v1_a_v1, w0 * (v1[0] * av2[0] + v1[1] * av2[1]),  //
      w0 * (v2[0] * av1[0] + v2[1] * av1[1]), w0 * (v2[0] * av2[0] + v2[1] * av2[1]);
  out.B.resize(2);
  out.B << w0 * (v1[0] * beta(0) + v1[1] * beta(1)), w0 * (v2[0] * beta(0) + v2[1] * beta(1));
  out.C.resize(2);
  out.C << v1[1], v2[1];
}

}  // namespace

BranchRealisation realise_branch_remainder(const BranchSplit& split) {
  const BranchCoefficients& remainder = split.remainder;
  const BranchCoefficients& denominator = split.denominator;
  if (denominator.size() == 0 || denominator(denominator.size() - 1) == 0.0) {
    throw std::invalid_argument("realise_branch_remainder: denominator's leading coefficient is 0");
  }
  const Eigen::Index n = denominator.size() - 1;
  if (remainder.size() > n) {
    throw std::invalid_argument("realise_branch_remainder: remainder is not strictly proper");
  }
  BranchRealisation out;
  out.A.resize(0, 0);
  out.B.resize(0);
  out.C.resize(0);
  if (n == 0) return out;

  const double w0 = frequency_scale(denominator);
  out.frequency_scale = w0;
  const double qn = denominator(n);
  // Scaled monic denominator sigma^n + sum alpha_k sigma^k and numerator sum beta_k sigma^k:
  // factor_k = w0^(k-n) / q_n, built by repeated multiplication (no pow).
  SmallVector alpha(n), beta(n);
  beta.setZero();
  double factor = 1.0 / qn;
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    factor /= w0;
    alpha(k) = denominator(k) * factor;
    if (k < remainder.size()) beta(k) = remainder(k) * factor;
  }
  // A numerically zero remainder (e.g. P an exact multiple of Q up to rounding): no states.
  const double polynomial_part =
      std::abs(split.g0) + std::abs(split.g1) * w0 + std::abs(split.g2) * w0 * w0;
  const double beta_max = beta.cwiseAbs().maxCoeff();
  const double gain_scale = std::max(beta_max, polynomial_part);
  if (beta_max <= 1e-13 * gain_scale || beta_max == 0.0) return out;

  if (n <= 2) {
    realise_small(alpha, beta, w0, out);
    return out;
  }

  // Observable companion form: subdiagonal ones, last column -alpha, C = e_n^T, B = beta.
  SmallMatrix Ao = SmallMatrix::Zero(n, n);
  for (Eigen::Index i = 1; i < n; ++i) Ao(i, i - 1) = 1.0;
  Ao.col(n - 1) = -alpha;

  // Arnoldi with re-orthogonalisation: orthonormal basis V of the controllable subspace.
  const double a_norm = std::max(1.0, Ao.norm());
  SmallMatrix V(n, n);
  Eigen::Index r = 0;
  SmallVector v = beta / beta.norm();
  while (r < n) {
    V.col(r) = v;
    ++r;
    SmallVector w = Ao * v;
    for (int pass = 0; pass < 2; ++pass) {
      for (Eigen::Index j = 0; j < r; ++j) w -= V.col(j).dot(w) * V.col(j);
    }
    if (w.norm() <= 1e-10 * a_norm) break;
    v = w / w.norm();
  }
  const auto basis = V.leftCols(r);

  // Back to s: eta' = w0 (V^T Ao V) eta + w0 V^T beta xi, p = Co V eta (Co = e_n^T).
  out.A = w0 * (basis.transpose() * Ao * basis);
  out.B = w0 * (basis.transpose() * beta);
  out.C = basis.row(n - 1);
  return out;
}

}  // namespace hisnet::runtime
