#pragma once
/// \file
/// Minimal, well-scaled state-space realisation of the strictly proper part of a branch operator
/// (docs/MODEL.md §3.4): p_sp = H(s) xi with H = remainder/denominator, deg remainder < deg
/// denominator.

#include <Eigen/Dense>

#include "runtime/vehicle/branch_operator.h"

namespace hisnet::runtime {

/// eta' = A eta + B xi,  p_sp = C eta. At most kMaxBranchOrder states, stored on the stack.
struct BranchRealisation {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBranchOrder, kMaxBranchOrder> A;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBranchOrder, 1> B;
  Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxBranchOrder> C;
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
/// algebraic in Delta. Allocation-free (fixed-capacity storage).
BranchRealisation realise_branch_remainder(const BranchSplit& split);

}  // namespace hisnet::runtime
