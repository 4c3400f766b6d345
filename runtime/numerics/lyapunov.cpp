#include "runtime/numerics/lyapunov.h"

#include <cmath>
#include <complex>
#include <string>

#include <Eigen/Eigenvalues>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {

namespace {

std::string complex_text(std::complex<double> z) {
  return format_number(z.real()) + (z.imag() < 0 ? "-" : "+") + format_number(std::abs(z.imag())) +
         "i";
}

}  // namespace

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  using Complex = std::complex<double>;
  const Eigen::Index n = A.rows();
  if (A.cols() != n || Q.rows() != n || Q.cols() != n) {
    throw ModelError("Lyapunov equation: A is " + std::to_string(A.rows()) + "x" +
                     std::to_string(A.cols()) + " and Q " + std::to_string(Q.rows()) + "x" +
                     std::to_string(Q.cols()) + "; both must be square of one size");
  }
  if (n == 0) return Eigen::MatrixXd(0, 0);
  // A = U T U^H with T upper triangular; P = U Y U^H turns the equation into
  // T Y + Y T^H = F := -U^H Q U, whose column j involves only the columns k > j of Y:
  // (T + conj(T_jj) I) y_j = f_j - sum_{k>j} conj(T_jk) y_k, a triangular solve.
  const Eigen::ComplexSchur<Eigen::MatrixXcd> schur(A.cast<Complex>());
  if (schur.info() != Eigen::Success) {
    throw ModelError("Lyapunov equation: the Schur decomposition of A (" + std::to_string(n) + "x" +
                     std::to_string(n) + ") did not converge");
  }
  const Eigen::MatrixXcd& T = schur.matrixT();
  const Eigen::MatrixXcd& U = schur.matrixU();
  const Eigen::MatrixXcd F = -(U.adjoint() * Q.cast<Complex>() * U);
  const double scale = std::max(1.0, T.cwiseAbs().maxCoeff());
  Eigen::MatrixXcd Y(n, n);
  Eigen::MatrixXcd shifted = T;
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    Eigen::VectorXcd rhs = F.col(j);
    for (Eigen::Index k = j + 1; k < n; ++k) rhs -= std::conj(T(j, k)) * Y.col(k);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Complex d = T(i, i) + std::conj(T(j, j));
      if (std::abs(d) <= 64 * 2.220446049250313e-16 * scale) {
        throw ModelError(
            "Lyapunov equation A P + P A^T + Q = 0 has no unique solution: the "
            "eigenvalues " +
            complex_text(T(i, i)) + " and " + complex_text(T(j, j)) +
            " of A sum to (nearly) zero (A is not stable)");
      }
      shifted(i, i) = d;
    }
    Y.col(j) = shifted.triangularView<Eigen::Upper>().solve(rhs);
  }
  const Eigen::MatrixXd P = (U * Y * U.adjoint()).real();
  return 0.5 * (P + P.transpose());
}

}  // namespace hisnet::runtime
