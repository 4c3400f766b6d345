#pragma once
/// \file
/// Branch operators of candidate networks with realistic magnitudes (docs/MODEL.md §7 table),
/// G(s) = s Z_N(s) + 1/C_A, for the runtime tests.

#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime::testing {

inline constexpr double kR = 1e8;    // Pa s/m^3
inline constexpr double kI = 1e6;    // kg/m^4
inline constexpr double kC = 1e-11;  // m^3/Pa

/// N17, C || (R + I): Z_N = (R + I s)/(I C s^2 + R C s + 1).
inline BranchOperator n17_branch(double C_A, double R = kR, double I = kI, double C = kC) {
  return branch_from_network_impedance({R, I}, {1.0, R * C, I * C}, C_A);
}
/// N12, R + (I || C): Z_N = (R I C s^2 + I s + R)/(I C s^2 + 1).
inline BranchOperator n12_branch(double C_A, double R = kR, double I = kI, double C = kC) {
  return branch_from_network_impedance({R, I, R * I * C}, {1.0, 0.0, I * C}, C_A);
}
/// N9, I || C: Z_N = I s/(I C s^2 + 1).
inline BranchOperator n9_branch(double C_A, double I = kI, double C = kC) {
  return branch_from_network_impedance({0.0, I}, {1.0, 0.0, I * C}, C_A);
}
/// N2, I: Z_N = I s.
inline BranchOperator n2_branch(double C_A, double I = kI) {
  return branch_from_network_impedance({0.0, I}, {1.0}, C_A);
}

/// A half-car-named model (inputs z_rL, z_rR, M_x; the 9 outputs) whose damping is within the
/// Lyapunov solver's rounding though is_stable passes it: poles -2e-9 +- 300i beside -1e6.
inline StateSpace nearly_lossless_half_car() {
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(3, 3);
  ss.A << -2e-9, 300, 0, -300, -2e-9, 0, 0, 0, -1e6;
  ss.B = Eigen::MatrixXd::Ones(3, 3);
  ss.C = Eigen::MatrixXd::Ones(9, 3);
  ss.D = Eigen::MatrixXd::Zero(9, 3);
  ss.D1 = Eigen::MatrixXd::Zero(9, 3);
  ss.state_names = {"x1", "x2", "x3"};
  ss.input_names.assign(half_car::kInputNames.begin(), half_car::kInputNames.end());
  ss.output_names.assign(half_car::kOutputNames.begin(), half_car::kOutputNames.end());
  return ss;
}

}  // namespace hisnet::runtime::testing
