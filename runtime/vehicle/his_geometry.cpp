#include "runtime/vehicle/his_geometry.h"

namespace hisnet::runtime {

HisGeometry his_geometry(const VehicleParameters& p) {
  HisGeometry g;
  g.A_u = p.upper_area();
  g.A_l = p.lower_area();
  g.T << -1.0, -p.l_L, 1.0, 0.0,  //
      -1.0, p.l_R, 0.0, 1.0;
  g.a_A << -g.A_u, g.A_l;
  g.a_B << g.A_l, -g.A_u;
  const double c_valve = g.A_u * g.A_u * p.R_u + g.A_l * g.A_l * p.R_l;
  g.C_v = Eigen::Vector2d(c_valve, c_valve).asDiagonal();
  g.K_s = Eigen::Vector2d(p.k_L, p.k_R).asDiagonal();
  return g;
}

}  // namespace hisnet::runtime
