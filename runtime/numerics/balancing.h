#pragma once
/// \file
/// Diagonal balancing of a square matrix before an eigenvalue decomposition (Parlett & Reinsch,
/// the scaling half of LAPACK's dgebal). The half-car's A mixes rows of order 1 with rows of order
/// R/I or 1/(R C) (up to 1e11 rad/s at the bounds of the search): such a matrix is far from normal,
/// and an unbalanced QR iteration perturbs its slow eigenvalues by eps * ||A|| times their
/// condition number, enough to move a stable roll mode into the right half plane (docs/MODEL.md
/// §10, "Poles"). Scaling by powers of two is exact, so the balanced matrix has the same
/// eigenvalues.

#include <Eigen/Dense>

namespace hisnet::runtime {

/// D^-1 A D with D diagonal, entries powers of two, chosen so each off-diagonal row and column of
/// the result have comparable 1-norms. Zero rows or columns are left alone.
Eigen::MatrixXd balanced(const Eigen::MatrixXd& A);

}  // namespace hisnet::runtime
