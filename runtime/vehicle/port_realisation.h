#pragma once
/// \file
/// Minimal, well-scaled MIMO state-space realisation of the strictly proper remainder of a
/// pipeline's port operator (docs/MODEL.md §3.7): p_sp = R(s) w with R = N(s)/den(s) k x k,
/// w the pipeline's port volumes (A_e Delta restricted to its chambers).

#include <Eigen/Dense>

#include "runtime/vehicle/port_split.h"

namespace hisnet::runtime {

/// eta' = A eta + B w,  p_sp = C eta.
struct PortRealisation {
  Eigen::MatrixXd A;  ///< r x r
  Eigen::MatrixXd B;  ///< r x k
  Eigen::MatrixXd C;  ///< k x r
  /// Frequency scale omega_0 (rad/s) used to normalise the coefficients.
  double frequency_scale = 1.0;
  Eigen::Index states() const { return A.rows(); }
};

/// Realises split.remainder / split.denominator with as many states as the McMillan degree of
/// R (up to the rank tolerance). Steps: frequency scaling s = omega_0 sigma so the monic
/// denominator has O(1) coefficients (as runtime/vehicle/branch_realisation.h); the block
/// observable companion form in sigma (k n states, observable by construction: C = [0 .. 0 I],
/// A = companion (x) I_k); block Arnoldi onto its controllable subspace, each new block
/// orthogonalised twice against the basis and reduced by an SVD (singular values <= 1e-10 of
/// the block's scale dropped), which leaves a controllable and observable, i.e. minimal,
/// orthogonally transformed realisation; scaling back to s. The benchmark-form remainder
/// r/Q 1 1^T (rank one) gets deg Q states, not 2 deg Q. A remainder that is rounding noise next
/// to the polynomial part (max |N_j| <= 1e-13 of the split's size at omega_0) gets no states.
void realise_port_remainder(const PortSplit& split, PortRealisation& out);
PortRealisation realise_port_remainder(const PortSplit& split);

}  // namespace hisnet::runtime
