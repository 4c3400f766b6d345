#pragma once
/// \file
/// Branch operators of candidate networks with realistic magnitudes (docs/MODEL.md §7 table),
/// G(s) = s Z_N(s) + 1/C_A, for the runtime tests.

#include "runtime/vehicle/branch_operator.h"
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

}  // namespace hisnet::runtime::testing
