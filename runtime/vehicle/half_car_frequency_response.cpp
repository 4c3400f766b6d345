#include "runtime/vehicle/half_car_frequency_response.h"

#include <complex>

#include "runtime/vehicle/his_admittance.h"

namespace hisnet::runtime {

Eigen::MatrixXcd half_car_frequency_response(const VehicleParameters& p,
                                             const BranchOperator& branch_A,
                                             const BranchOperator& branch_B,
                                             std::complex<double> s) {
  p.validate();
  using cd = std::complex<double>;
  Eigen::Matrix<double, 2, 4> T;
  T << -1.0, -p.l_L, 1.0, 0.0,  //
      -1.0, p.l_R, 0.0, 1.0;
  const Eigen::Matrix2cd strut = Eigen::Vector2cd(p.k_L, p.k_R).asDiagonal().toDenseMatrix() +
                                 his_strut_stiffness(p, branch_A, branch_B, s);  // K_s + s Y(s)
  const cd ktL = p.k_tL + p.c_tL * s, ktR = p.k_tR + p.c_tR * s;
  Eigen::Matrix4cd Z = (s * s) * Eigen::Vector4cd(p.m_s, p.I_r, p.m_uL, p.m_uR).asDiagonal();
  Z += T.transpose().cast<cd>() * strut * T.cast<cd>();
  Z(2, 2) += ktL;
  Z(3, 3) += ktR;
  Eigen::Matrix<cd, 4, 3> rhs = Eigen::Matrix<cd, 4, 3>::Zero();  // [B_r(s), e_theta]
  rhs(2, 0) = ktL;
  rhs(3, 1) = ktR;
  rhs(1, 2) = 1.0;
  const Eigen::Matrix<cd, 4, 3> q = Z.partialPivLu().solve(rhs);
  const Eigen::Matrix<cd, 2, 3> delta = T.cast<cd>() * q;
  const Eigen::Matrix<cd, 2, 3> force = strut * delta;
  Eigen::MatrixXcd H(9, 3);
  for (int j = 0; j < 3; ++j) {
    const cd zrL = j == 0 ? 1.0 : 0.0, zrR = j == 1 ? 1.0 : 0.0;
    H(0, j) = q(0, j);
    H(1, j) = q(1, j);
    H(2, j) = s * s * q(0, j);
    H(3, j) = delta(0, j);
    H(4, j) = delta(1, j);
    H(5, j) = force(0, j);
    H(6, j) = force(1, j);
    H(7, j) = ktL * (zrL - q(2, j));
    H(8, j) = ktR * (zrR - q(3, j));
  }
  return H;
}

}  // namespace hisnet::runtime
