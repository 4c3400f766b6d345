#pragma once
/// \file
/// Direct Laplace-domain solve of the half-car (docs/MODEL.md §2), independent of the state-space
/// realisation: used to verify half_car_state_space and for frequency-domain analyses.

#include <complex>

#include <Eigen/Dense>

#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

/// H(s), 9 outputs x 3 inputs in the order of half_car::kOutputNames / kInputNames, from
/// [M s^2 + T^T (K_s + s Y(s)) T + K_t(s)] q = B_r(s) z_r + e_theta M_x, with s Y(s) from the
/// closed form of docs/MODEL.md §3.3 (his_strut_stiffness), then
/// z_s, theta, zdd_s = s^2 z_s, Delta = T q, F = (K_s + s Y) Delta, F_t = K_t(s) (z_r - z_u).
Eigen::MatrixXcd half_car_frequency_response(const VehicleParameters& p,
                                             const BranchOperator& branch_A,
                                             const BranchOperator& branch_B,
                                             std::complex<double> s);

}  // namespace hisnet::runtime
