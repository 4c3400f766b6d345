#pragma once
/// \file
/// Single-rod double-acting strut cylinder (docs/MODEL.md §3.1): body fixed to the wheel, rod to the
/// vehicle body. Lower chamber = full bore A_l = π D_b²/4 below the piston; upper chamber =
/// annulus A_u = π (D_b² − D_r²)/4 on the rod side. Strut compression Δ (wheel up relative to
/// body) moves the piston down in the cylinder:
///
///   V_l(Δ) = V_dead + A_l (s/2 − Δ),   V_u(Δ) = V_dead + A_u (s/2 + Δ)
///   dV_l/dt = −A_l v,   dV_u/dt = +A_u v,   v = dΔ/dt,
///
/// with the piston at mid-stroke s/2 in static equilibrium. Force on the body (up positive),
/// dynamic part: F_h = A_l δp_l − A_u δp_u; static part (p_0 − p_atm) A_rod (the rod passes
/// to atmosphere), carried together with the coil-spring preload (docs/MODEL.md §9). The model
/// flags |Δ| > s/2 (stroke exceeded); a volume is floored at V_dead/10 only to keep the
/// equations defined in such a flagged run.

#include <string_view>

namespace hisnet::physical {

struct CylinderParameters {
  double bore = 0.05;         ///< D_b (m)
  double rod = 0.02;          ///< D_r (m), < D_b
  double stroke = 0.2;        ///< s (m), [0.01, 2]
  double dead_volume = 2e-5;  ///< V_dead per chamber (m^3), [1e-7, 1e-2]

  void validate(std::string_view name) const;  ///< throws runtime::ParameterError
};

class Cylinder {
 public:
  explicit Cylinder(const CylinderParameters& parameters, std::string_view name = "cylinder");

  const CylinderParameters& parameters() const { return parameters_; }
  double lower_area() const { return a_l_; }  ///< A_l (m^2)
  double upper_area() const { return a_u_; }  ///< A_u (m^2)
  double rod_area() const { return a_l_ - a_u_; }

  double lower_volume(double compression) const;
  double upper_volume(double compression) const;
  double lower_volume_rate(double velocity) const { return -a_l_ * velocity; }
  double upper_volume_rate(double velocity) const { return a_u_ * velocity; }
  /// Dynamic force on the body F_h = A_l δp_l − A_u δp_u (N).
  double force(double dp_lower, double dp_upper) const { return a_l_ * dp_lower - a_u_ * dp_upper; }
  /// |Δ| <= s/2.
  bool within_stroke(double compression) const;

 private:
  CylinderParameters parameters_;
  double a_l_;
  double a_u_;
};

}  // namespace hisnet::physical
