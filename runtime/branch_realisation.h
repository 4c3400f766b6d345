#pragma once
/// \file
/// Minimal, well-scaled state-space realisation of the strictly proper part of a branch operator
/// (model.md §3.4): p_sp = H(s) xi with H = remainder/denominator, deg remainder < deg denominator.

#include <Eigen/Dense>

#include "runtime/branch_operator.h"

namespace hisnet::runtime {

/// eta' = A eta + B xi,  p_sp = C eta.
struct BranchRealisation {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  /// Frequency scale omega_0 (rad/s) used to normalise the coefficients.
  double frequency_scale = 1.0;
};

/// Realises split.remainder/split.denominator (denominator's last coefficient nonzero, deg
/// remainder < deg denominator). Steps: frequency scaling s = omega_0 sigma so the monic
/// denominator has O(1) coefficients; observable companion form in sigma; Arnoldi (orthonormal
/// Krylov) reduction onto the controllable subspace, which removes modes cancelled by common
/// factors and leaves a minimal, orthogonally transformed realisation; scaling back to s. A
/// remainder that is rounding noise next to the polynomial part (|remainder| <= 1e-13 |G| at
/// omega_0) gives zero states. No integrator states are added: the accumulator pressure stays
/// algebraic in Delta.
BranchRealisation realise_branch_remainder(const BranchSplit& split);

}  // namespace hisnet::runtime
