#include "runtime/numerics/balancing.h"

#include <cmath>

namespace hisnet::runtime {

Eigen::MatrixXd balanced(const Eigen::MatrixXd& A) {
  Eigen::MatrixXd B = A;
  const Eigen::Index n = B.rows();
  constexpr double radix = 2.0;
  constexpr double radix2 = radix * radix;
  // Each sweep scales row i by 1/f and column i by f when that cuts their joint off-diagonal norm
  // by 5 % or more (the dgebal rule); it terminates because every accepted step shrinks a positive
  // norm by a fixed factor. The sweep cap only guards against non-finite input.
  for (int sweep = 0; sweep < 1000; ++sweep) {
    bool converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = B.col(i).cwiseAbs().sum() - std::abs(B(i, i));
      double r = B.row(i).cwiseAbs().sum() - std::abs(B(i, i));
      if (c == 0.0 || r == 0.0 || !std::isfinite(c) || !std::isfinite(r)) continue;
      const double s = c + r;
      double f = 1.0;
      double g = r / radix;
      while (c < g) {
        f *= radix;
        c *= radix2;
      }
      g = r * radix;
      while (c > g) {
        f /= radix;
        c /= radix2;
      }
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        B.row(i) /= f;
        B.col(i) *= f;
      }
    }
    if (converged) break;
  }
  return B;
}

}  // namespace hisnet::runtime
