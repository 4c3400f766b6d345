#pragma once
/// \file
/// The continuous Lyapunov equation A P + P A^T + Q = 0 (docs/MODEL.md §5.6), solved by
/// Bartels and Stewart's method on the complex Schur form of A: O(n^3), exact to rounding for
/// any pole placement (no frequency grid a lightly damped resonance could fall between).

#include <Eigen/Dense>

namespace hisnet::runtime {

/// P with A P + P A^T + Q = 0 for square A and symmetric Q of its size. The solution is unique
/// when no two eigenvalues of A satisfy lambda_i + conj(lambda_j) = 0, which holds for every
/// stable A; throws ModelError (naming the two eigenvalues) when a pair comes within rounding of
/// it (a stable A can, with a pole within 64 eps max|lambda| of the axis), when the Schur
/// decomposition fails, and when the shapes differ. The result is symmetrised.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

}  // namespace hisnet::runtime
