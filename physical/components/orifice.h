#pragma once
/// \file
/// Sharp-edged fixed orifice (damper valves and accumulator inlet; docs/MODEL.md §4, §6.3).
///
/// Flow law (MathWorks Simscape Fluids "Fixed Orifice", https://ww2.mathworks.cn/help/hydro/ref/
/// fixedorifice.html): turbulent Q ∝ sqrt(Δp) with a smooth laminar zone below p_cr,
///
///   Q(Δp) = K Δp / (Δp² + p_cr²)^{1/4},   K = C_d A_o sqrt(2/ρ),   A_o = π d_o²/4.
///
/// Laminar transition. p_cr is set by a critical *flow number* λ_cr, λ = (d_o/ν) sqrt(2|Δp|/ρ),
/// the transition variable of the Amesim/MapleSim orifice (Q = C_d,max tanh(2λ/λ_cr) A_o
/// sqrt(2|Δp|/ρ), MapleSim "Orifice" help). Matching the laminar slopes of the two laws gives
///
///   p_cr = max((ρ/8) (λ_cr ν / d_o)², p_cr,min).
///
/// p_cr,min is a numerical regularisation: a large orifice has a laminar zone of only tens of
/// pascals, a kink far below the integrator's pressure resolution, on which Newton iterations
/// chatter (10–100x more steps). Keeping the zone at least p_cr,min wide (default 1 kPa in the
/// physical stage) removes that; its effect on J is measured in docs/BENCHMARKS.md.
///
/// Inverse law (used where an orifice is in series with a flow-carrying pipe leg): with
/// w = Q²/K², squaring Q(Δp) gives K⁴Δp⁴ − Q⁴Δp² − Q⁴p_cr² = 0, hence
///
///   Δp(Q)² = (w/2) (w + sqrt(w² + 4 p_cr²)),  sign(Δp) = sign(Q).
///
/// Small-signal (tangent) resistance: R_tan(Q) = dΔp/dQ, R_tan(0) = sqrt(p_cr)/K; in the
/// turbulent limit R_tan → ρ|Q|/(C_d² A_o²) (docs/MODEL.md §4).

#include <string>
#include <string_view>

#include "physical/components/fluid.h"

namespace hisnet::physical {

struct OrificeParameters {
  double diameter = 0.01;                ///< d_o (m), [1e-4, 0.2]
  double discharge_coefficient = 0.7;    ///< C_d (-), [0.05, 1] (Simscape default 0.7)
  double critical_flow_number = 1000.0;  ///< λ_cr (-), [1, 1e6]
  double min_transition_pressure = 0.0;  ///< p_cr,min (Pa), [0, 1e6]

  /// Throws runtime::ParameterError naming "<name>.diameter" etc.
  void validate(std::string_view name) const;
};

class Orifice {
 public:
  /// Validates the parameters (name prefixes every error, e.g. "d_a").
  Orifice(const OrificeParameters& parameters, const FluidProperties& fluid,
          std::string_view name = "orifice");

  const OrificeParameters& parameters() const { return parameters_; }
  double area() const { return area_; }                 ///< A_o (m^2)
  double flow_gain() const { return gain_; }            ///< K (m^3/s/sqrt(Pa))
  double transition_pressure() const { return p_cr_; }  ///< p_cr (Pa)

  /// Q(Δp) (m^3/s) and dQ/dΔp (m^3/(s Pa)).
  double flow(double dp) const;
  double flow_derivative(double dp) const;
  /// Δp(Q) (Pa), the exact inverse of flow(), and dΔp/dQ = R_tan(Q) (Pa s/m^3).
  double pressure_drop(double Q) const;
  double tangent_resistance(double Q) const;
  /// Fully turbulent Δp = ρ Q|Q| / (2 C_d² A_o²) (the law the least-squares fit uses).
  double turbulent_pressure_drop(double Q) const;

 private:
  OrificeParameters parameters_;
  double density_;
  double area_;
  double gain_;
  double p_cr_;
};

/// Least-squares line through the origin fitted to the turbulent law over 0 <= Q <= Q_max
/// (docs/MODEL.md §4, the paper's Fig. 5 step): R_eq = (3/8) ρ Q_max / (C_d² A_o²).
double equivalent_linear_resistance(double diameter, double discharge_coefficient, double density,
                                    double flow_max);
/// Its inverse: d_o = [ (3/8) ρ Q_max / (C_d² R_eq) · 16/π² ]^{1/4}.
double orifice_diameter_for_resistance(double resistance, double discharge_coefficient,
                                       double density, double flow_max);

}  // namespace hisnet::physical
