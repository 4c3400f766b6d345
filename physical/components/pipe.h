#pragma once
/// \file
/// Rigid pipe, straight or coiled into a helix, as one lumped segment (docs/MODEL.md §4, §9):
/// fluid inertance plus friction.
///
///   I dQ/dt = Δp − Δp_f(Q),   I = ρ L / A_p,   A_p = π d²/4          (Rabie 2009, ch. 3)
///   Δp_f(Q) = (f(Re) L/d + ξ) ρ v|v| / 2,   v = Q/A_p,   Re = |v| d / ν  (Darcy–Weisbach)
///
/// Darcy friction factor f: laminar 64/Re (Hagen–Poiseuille, giving Δp_f = R_lam Q with
/// R_lam = 128 μ L/(π d⁴)); turbulent Blasius 0.3164 Re^{-1/4} (smooth pipe, Re < 1e5); blended
/// over 2000 <= Re <= 4000 with the C¹ smoothstep s = 3x² − 2x³, as Simscape "Pipe (IL)"
/// blends its laminar and turbulent regimes between Re_lam = 2000 and Re_tur = 4000
/// (https://ww2.mathworks.cn/help/hydro/ref/segmentedpipeline.html family). ξ is an optional
/// local (bend/fitting) loss coefficient. The fluid volume A_p L is lumped into the end nodes
/// (its compressibility; components/fluid_volume.h).
///
/// Coiled (helical) pipe, the fluid inerter's channel (coil_diameter D_c > 0; docs/MODEL.md §9.1):
/// the same inertance ρL/A_p (the coil's curvature does not change the column's mass), and a
/// friction factor raised by the secondary (Dean) flow of a curved pipe, with the Dean number
/// De = Re √(d/D_c):
///   laminar:   f_c/f_s = [1 − (1 − (11.6/De)^0.45)^(1/0.45)]^(−1) for De > 11.6, else 1
///              (White 1929, the usual laminar correlation for coiled tubes);
///   turbulent: f_c/f_s = max(1, Re (d/D_c)²)^(1/20) (Ito 1959, f_c (D_c/d)^½ law in its
///              power-law form; the max keeps it continuous where Ito's fit ends);
/// the two blended from Re_c = 2100 (1 + 12 √(d/D_c)) (the coil's higher critical Reynolds
/// number, Srinivasan et al. 1970) to Re_c + 2000, as the straight pipe blends 2000–4000.
/// The coil's size
/// (helix length at a pitch of d + 2 wall thicknesses) is coil_length().

#include <string_view>

#include "physical/components/fluid.h"

namespace hisnet::physical {

struct PipeParameters {
  double diameter = 0.012;              ///< d (m), [1e-3, 0.2]
  double length = 1.0;                  ///< L (m), [1e-3, 100]
  double local_loss_coefficient = 0.0;  ///< ξ (-), [0, 100]
  /// D_c (m): 0 for a straight pipe, else the helix's mean coil diameter, [3 d, 2] m.
  double coil_diameter = 0.0;

  bool coiled() const { return coil_diameter > 0.0; }
  /// The coil diameter for a bore: `wanted` widened to 3 bores (the least a coil allows), or 0
  /// (straight) when `wanted` is 0.
  static double coil_for_bore(double wanted, double bore) {
    return wanted > 0.0 ? (wanted > 3.0 * bore ? wanted : 3.0 * bore) : 0.0;
  }

  /// Throws runtime::ParameterError naming "<name>.diameter" etc.
  void validate(std::string_view name) const;
};

class Pipe {
 public:
  Pipe(const PipeParameters& parameters, const FluidProperties& fluid,
       std::string_view name = "pipe");

  const PipeParameters& parameters() const { return parameters_; }
  double area() const { return area_; }                         ///< A_p (m^2)
  double volume() const { return area_ * parameters_.length; }  ///< A_p L (m^3)
  double inertance() const { return inertance_; }               ///< ρL/A_p (kg/m^4)
  double laminar_resistance() const { return laminar_; }        ///< 128μL/(πd⁴) (Pa s/m^3)
  /// Helix length along its axis (m): turns L/(π D_c) at a pitch of d + 2 wall_thickness; the
  /// pipe's length for a straight pipe.
  double coil_length(double wall_thickness = kCoilWallThickness) const;
  /// Outer diameter of the coil, D_c + d + 2 wall_thickness (m); d + 2 wall for a straight pipe.
  double coil_outer_diameter(double wall_thickness = kCoilWallThickness) const;
  /// Wall thickness assumed for the size of a coil (m).
  static constexpr double kCoilWallThickness = 1e-3;

  double reynolds(double Q) const;
  /// Darcy friction factor f(Re) (Re > 0).
  double friction_factor(double reynolds_number) const;
  /// Δp_f(Q) (Pa), odd in Q, and dΔp_f/dQ (Pa s/m^3), >= R_lam.
  double pressure_drop(double Q) const;
  double pressure_drop_derivative(double Q) const;

 private:
  // φ(Re) = f Re / 64 (1 for laminar flow in a straight pipe) and dφ/dRe.
  void friction_ratio(double re, double& phi, double& dphi) const;
  // The coil's factors f_c/f_s (laminar, turbulent) and their derivatives in Re.
  void coil_factor_laminar(double re, double& c, double& dc) const;
  void coil_factor_turbulent(double re, double& c, double& dc) const;
  PipeParameters parameters_;
  double density_;
  double nu_;
  double area_;
  double inertance_;
  double laminar_;
  double curvature_ = 0.0;  // d / D_c (0 when straight)
};

}  // namespace hisnet::physical
