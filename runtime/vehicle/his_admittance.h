#pragma once
/// \file
/// The HIS 2x2 mechanical admittance in the closed form of docs/MODEL.md §3.3 (F_h = Y(s) v).

#include <complex>

#include <Eigen/Dense>

#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

/// s Y(s): the HIS strut stiffness, F_h = s Y(s) Delta. Written with Z_b = G/s substituted into
/// docs/MODEL.md §3.3, so it stays finite at s = 0:
///   sY_LL = s (A_u^2 R_u + A_l^2 R_l) + A_u^2 G_A + A_l^2 G_B
///   sY_RR = s (A_l^2 R_l + A_u^2 R_u) + A_l^2 G_A + A_u^2 G_B
///   sY_LR = sY_RL = -A_u A_l G_A - A_l A_u G_B
Eigen::Matrix2cd his_strut_stiffness(const VehicleParameters& p, const BranchOperator& branch_A,
                                     const BranchOperator& branch_B, std::complex<double> s);

/// Y(s) = his_strut_stiffness / s (docs/MODEL.md §3.3). Throws ModelError at s = 0.
Eigen::Matrix2cd his_mechanical_admittance(const VehicleParameters& p,
                                           const BranchOperator& branch_A,
                                           const BranchOperator& branch_B, std::complex<double> s);

}  // namespace hisnet::runtime
