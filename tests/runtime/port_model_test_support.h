#pragma once
/// \file
/// Helpers of the port-operator tests (issue 13): random evaluation points, a units-aware
/// comparison of transfer matrices, and small polynomial arithmetic for hand derivations.

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include <Eigen/Dense>

namespace hisnet::testing {

/// s = omega e^{i phi}, omega log-uniform over [0.3, 1000] rad/s (0.05 to 160 Hz, the load
/// cases' band), phi in [0.15, pi/2] (the right half-plane and the imaginary axis, away from the
/// stable poles). Below ~0.3 rad/s C (sI - A)^-1 B itself rounds at ~1e-10 of the scaled entries
/// (the branch path's distance to the direct solve at 0.1 rad/s is 1.1e-10 for N4).
inline std::complex<double> random_test_point(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> lg(-0.5, 3.0), phi(0.15, 1.5707963267948966);
  return std::polar(std::pow(10.0, lg(rng)), phi(rng));
}

/// max |A_ij - B_ij| / (r_i c_j), c_j = max_i |B_ij| (each input's scale), r_i = max_j |B_ij| /
/// c_j (each output's): a relative error that respects the rows' and columns' units.
inline double scaled_difference(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B) {
  Eigen::VectorXd c = B.cwiseAbs().colwise().maxCoeff().transpose();
  for (Eigen::Index j = 0; j < c.size(); ++j) c(j) = c(j) > 0.0 ? c(j) : 1.0;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < B.rows(); ++i) {
    double r = 0.0;
    for (Eigen::Index j = 0; j < B.cols(); ++j) r = std::max(r, std::abs(B(i, j)) / c(j));
    if (r == 0.0) r = 1.0;
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      worst = std::max(worst, std::abs(A(i, j) - B(i, j)) / (r * c(j)));
    }
  }
  return worst;
}

using Poly = std::vector<double>;  // ascending powers of s

inline Poly poly_add(const Poly& a, const Poly& b) {
  Poly out(std::max(a.size(), b.size()), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) out[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) out[i] += b[i];
  return out;
}
inline Poly poly_mul(const Poly& a, const Poly& b) {
  Poly out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) out[i + j] += a[i] * b[j];
  }
  return out;
}
inline Poly poly_scale(const Poly& a, double f) {
  Poly out = a;
  for (double& x : out) x *= f;
  return out;
}

}  // namespace hisnet::testing
