#pragma once
/// \file
/// Straight rigid pipe as one lumped segment (docs/MODEL.md §4, §9): fluid inertance plus friction.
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

#include <string_view>

#include "physical/components/fluid.h"

namespace hisnet::physical {

struct PipeParameters {
  double diameter = 0.012;              ///< d (m), [1e-3, 0.2]
  double length = 1.0;                  ///< L (m), [1e-3, 100]
  double local_loss_coefficient = 0.0;  ///< ξ (-), [0, 100]

  /// Throws runtime::ParameterError naming "<name>.diameter" etc.
  void validate(std::string_view name) const;
};

class StraightPipe {
 public:
  StraightPipe(const PipeParameters& parameters, const FluidProperties& fluid,
               std::string_view name = "pipe");

  const PipeParameters& parameters() const { return parameters_; }
  double area() const { return area_; }                         ///< A_p (m^2)
  double volume() const { return area_ * parameters_.length; }  ///< A_p L (m^3)
  double inertance() const { return inertance_; }               ///< ρL/A_p (kg/m^4)
  double laminar_resistance() const { return laminar_; }        ///< 128μL/(πd⁴) (Pa s/m^3)

  double reynolds(double Q) const;
  /// Darcy friction factor f(Re) (Re > 0).
  double friction_factor(double reynolds_number) const;
  /// Δp_f(Q) (Pa), odd in Q, and dΔp_f/dQ (Pa s/m^3), >= R_lam.
  double pressure_drop(double Q) const;
  double pressure_drop_derivative(double Q) const;

 private:
  // φ(Re) = f Re / 64 (1 when laminar) and dφ/dRe.
  void friction_ratio(double re, double& phi, double& dphi) const;
  PipeParameters parameters_;
  double density_;
  double nu_;
  double area_;
  double inertance_;
  double laminar_;
};

}  // namespace hisnet::physical
