#include "runtime/vehicle/port_realisation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/SVD>

namespace hisnet::runtime {
namespace {

// omega_0 = |d_k/d_n|^(1/(n-k)) for the lowest nonzero d_k (branch_realisation.cpp's rule).
double frequency_scale(const Eigen::VectorXd& d) {
  const Eigen::Index n = d.size() - 1;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (d(k) != 0.0) return std::pow(std::abs(d(k) / d(n)), 1.0 / double(n - k));
  }
  return 1.0;
}

// Size of the polynomial part at omega_0, for the "remainder is rounding noise" test.
double polynomial_part(const PortSplit& split, double w0) {
  return split.M0.cwiseAbs().maxCoeff() + split.M1.cwiseAbs().maxCoeff() * w0 +
         split.M2.cwiseAbs().maxCoeff() * w0 * w0;
}

// Appends to V (columns [0, r)) an orthonormal basis of the part of W orthogonal to them, the
// directions with singular values > tol; returns the new column count.
Eigen::Index extend_basis(Eigen::MatrixXd& V, Eigen::Index r, Eigen::MatrixXd W, double tol) {
  for (int pass = 0; pass < 2; ++pass) {
    if (r > 0) W -= V.leftCols(r) * (V.leftCols(r).transpose() * W);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(W, Eigen::ComputeThinU);
  const Eigen::VectorXd& sigma = svd.singularValues();
  Eigen::Index added = 0;
  while (added < sigma.size() && sigma(added) > tol && r + added < V.cols()) ++added;
  V.middleCols(r, added) = svd.matrixU().leftCols(added);
  return r + added;
}

}  // namespace

void realise_port_remainder(const PortSplit& split, PortRealisation& out) {
  const Eigen::VectorXd& den = split.denominator;
  if (den.size() == 0 || den(den.size() - 1) == 0.0) {
    throw std::invalid_argument("realise_port_remainder: denominator's leading coefficient is 0");
  }
  const Eigen::Index n = den.size() - 1, k = split.ports();
  if (split.remainder.rows() != k || split.remainder.cols() != k * n) {
    throw std::invalid_argument("realise_port_remainder: remainder is not k x (k deg den)");
  }
  out.A.resize(0, 0);
  out.B.resize(0, k);
  out.C.resize(k, 0);
  out.frequency_scale = 1.0;
  if (n == 0) return;

  const double w0 = frequency_scale(den);
  out.frequency_scale = w0;
  // Scaled monic denominator sigma^n + sum alpha_j sigma^j, numerator blocks beta_j = N_j
  // w0^(j-n) / d_n, stacked: Bo = [beta_0; ...; beta_{n-1}] (k n x k).
  Eigen::VectorXd alpha(n);
  Eigen::MatrixXd Bo(k * n, k);
  double factor = 1.0 / den(n);
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    factor /= w0;
    alpha(j) = den(j) * factor;
    Bo.middleRows(j * k, k) = split.remainder.middleCols(j * k, k) * factor;
  }
  const double beta_max = Bo.cwiseAbs().maxCoeff();
  const double polynomial = polynomial_part(split, w0);
  if (beta_max == 0.0 || beta_max <= 1e-13 * std::max(beta_max, polynomial)) return;

  // Block observable companion form: Ao = companion(alpha) (x) I_k, Co = [0 ... 0 I_k].
  Eigen::MatrixXd Ao = Eigen::MatrixXd::Zero(k * n, k * n);
  for (Eigen::Index i = 1; i < n; ++i) {
    Ao.block(i * k, (i - 1) * k, k, k).setIdentity();
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    Ao.block(i * k, (n - 1) * k, k, k).diagonal().setConstant(-alpha(i));
  }

  // Block Arnoldi: orthonormal basis V of the controllable subspace span{Bo, Ao Bo, ...}.
  const double a_norm = std::max(1.0, Ao.norm());
  Eigen::MatrixXd V(k * n, k * n);
  const double b_norm = Bo.norm();
  // The division leaves rounding of the polynomial part's size in the remainder (e.g. s R_u Q
  // beside a rank-one branch remainder): directions below that floor are noise, not states.
  const double floor = std::max(1e-10, 1e-12 * polynomial / b_norm);
  Eigen::Index r = extend_basis(V, 0, Bo / b_norm, floor);
  Eigen::Index block_begin = 0;
  while (r > block_begin && r < k * n) {
    const Eigen::Index block_end = r;
    r = extend_basis(V, r, Ao * V.middleCols(block_begin, block_end - block_begin), 1e-10 * a_norm);
    block_begin = block_end;
  }
  const auto basis = V.leftCols(r);

  // Back to s: eta' = w0 (V^T Ao V) eta + w0 V^T Bo w, p = Co V eta.
  out.A.noalias() = w0 * (basis.transpose() * Ao * basis);
  out.B.noalias() = w0 * (basis.transpose() * Bo);
  out.C = basis.bottomRows(k);
}

PortRealisation realise_port_remainder(const PortSplit& split) {
  PortRealisation out;
  realise_port_remainder(split, out);
  return out;
}

}  // namespace hisnet::runtime
