#include "runtime/vehicle/his_admittance.h"

#include <complex>

#include "runtime/errors.h"

namespace hisnet::runtime {

Eigen::Matrix2cd his_strut_stiffness(const VehicleParameters& p, const BranchOperator& branch_A,
                                     const BranchOperator& branch_B, std::complex<double> s) {
  validate_branch(branch_A, "branch A");
  validate_branch(branch_B, "branch B");
  // Port areas: left-upper (A1), right-lower (A2), left-lower (B1), right-upper (B2).
  const double A_Lu = p.upper_area(), A_Ru = p.upper_area();
  const double A_Ll = p.lower_area(), A_Rl = p.lower_area();
  const double R_Au = p.R_u, R_Bu = p.R_u, R_Al = p.R_l, R_Bl = p.R_l;
  const std::complex<double> G_A = evaluate_branch(branch_A, s);
  const std::complex<double> G_B = evaluate_branch(branch_B, s);
  Eigen::Matrix2cd sY;
  sY(0, 0) = s * (A_Lu * A_Lu * R_Au + A_Ll * A_Ll * R_Bl) + A_Lu * A_Lu * G_A + A_Ll * A_Ll * G_B;
  sY(1, 1) = s * (A_Rl * A_Rl * R_Al + A_Ru * A_Ru * R_Bu) + A_Rl * A_Rl * G_A + A_Ru * A_Ru * G_B;
  sY(0, 1) = -A_Lu * A_Rl * G_A - A_Ll * A_Ru * G_B;
  sY(1, 0) = sY(0, 1);
  return sY;
}

Eigen::Matrix2cd his_mechanical_admittance(const VehicleParameters& p,
                                           const BranchOperator& branch_A,
                                           const BranchOperator& branch_B, std::complex<double> s) {
  if (s == 0.0) throw ModelError("his_mechanical_admittance: Y(s) is unbounded at s = 0");
  return his_strut_stiffness(p, branch_A, branch_B, s) / s;
}

}  // namespace hisnet::runtime
