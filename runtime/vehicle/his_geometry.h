#pragma once
/// \file
/// Kinematic and valve matrices of the anti-roll HIS (docs/MODEL.md §1, §3.1, §3.4).

#include <Eigen/Dense>

#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

struct HisGeometry {
  double A_u = 0.0;  ///< upper (annulus) chamber area (m^2)
  double A_l = 0.0;  ///< lower (full-bore) chamber area (m^2)
  /// Delta = T q, q = [z_s, theta, z_uL, z_uR]; T = [-D, I] (docs/MODEL.md §1).
  Eigen::Matrix<double, 2, 4> T;
  /// Branch flow vectors xi_X = a_X^T Delta: a_A = [-A_Lu, A_Rl], a_B = [A_Ll, -A_Ru] (§3.4).
  Eigen::Vector2d a_A, a_B;
  /// Port-valve damping C_v = diag(A_u^2 R_u + A_l^2 R_l, same) (§3.4).
  Eigen::Matrix2d C_v;
  /// Coil springs K_s = diag(k_L, k_R) (§2).
  Eigen::Matrix2d K_s;
};

HisGeometry his_geometry(const VehicleParameters& p);

}  // namespace hisnet::runtime
