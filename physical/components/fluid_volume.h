#pragma once
/// \file
/// Compressible fluid volume (cylinder chambers, pipeline nodes, junctions; docs/MODEL.md §4, §9):
/// oil with entrained air, whose effective bulk modulus collapses as the pressure falls towards
/// zero (the lumped aeration model of Simscape's isothermal liquid and of Amesim/Hopsan's
/// "effective bulk modulus with air content"; docs/MODEL.md §9.2).
///
/// A volume V holding the reference volume W of liquid (its mass over ρ_0) at gauge deviation
/// δp = p − p_0 is shared by the liquid, of linear density ρ_0 (1 + δp/β_e) (components/fluid.h),
/// and the entrained air, α W p_atm / p (isothermal; α the air's volume fraction at the standard
/// atmosphere p_atm = 101 325 Pa), so
///
///   W = V φ(δp),   φ(δp) = 1 / [ 1/(1 + δp/β_e) + α p_atm/p ],
///   φ'(δp) = φ² [ (1/β_e)/(1 + δp/β_e)² + α p_atm/p² ].
///
/// Conservation of mass with reference-volume inflow Q_in, dW/dt = Q_in, gives the pressure rate
///
///   dδp/dt = (Q_in − φ dV/dt) / (V φ').
///
/// The small-signal compliance is V φ'(0); without air (α = 0) φ = 1 + δp/β_e, φ' = 1/β_e and
/// this is the usual dδp/dt = (β_e/V)[Q_in − (1 + δp/β_e) dV/dt]. With air the compliance grows
/// as α p_atm V/p² when p falls, so a volume that loses liquid falls towards zero absolute
/// pressure only as its liquid is drawn out, and reaches it only when it is empty (the law's
/// domain, p > 0, ends there: NaN, which the solver refuses). Stored (elastic) energy at fixed V: V
/// ∫₀^δp x φ'(x) dx (V δp²/(2β_e) without air). Sources: Rabie, Fluid Power Engineering (2009) ch.
/// 3; Hopsan HydraulicVolume; Simscape "Isothermal Liquid Properties (IL)" entrained-air model.

#include <cmath>
#include <limits>

namespace hisnet::physical {

class FluidVolumeLaw {
 public:
  /// β_e (Pa), α (-, >= 0) at the standard atmosphere, p_0 absolute (Pa).
  FluidVolumeLaw(double bulk_modulus, double air_fraction, double system_pressure)
      : beta_(bulk_modulus), air_(air_fraction * kStandardAtmosphere), p0_(system_pressure) {}

  /// The pressure α refers to (Pa): the standard atmosphere, not the ambient pressure of the
  /// static loads (an ambient of 0 must not remove the air).
  static constexpr double kStandardAtmosphere = 101325.0;

  /// φ = W/V at δp (NaN outside the domain p > 0).
  double density_ratio(double dp) const {
    const double liquid = 1.0 + dp / beta_;
    if (air_ == 0.0) return liquid;
    const double p = p0_ + dp;
    if (!(p > 0.0) || !(liquid > 0.0)) return kNaN;
    return 1.0 / (1.0 / liquid + air_ / p);
  }
  /// dφ/dδp (NaN outside the domain).
  double density_ratio_derivative(double dp) const {
    if (air_ == 0.0) return 1.0 / beta_;
    const double liquid = 1.0 + dp / beta_;
    const double p = p0_ + dp;
    if (!(p > 0.0) || !(liquid > 0.0)) return kNaN;
    const double phi = 1.0 / (1.0 / liquid + air_ / p);
    return phi * phi * (1.0 / (beta_ * liquid * liquid) + air_ / (p * p));
  }
  /// dδp/dt of a volume V (m^3) changing at dV/dt (m^3/s), at δp (Pa), with inflow Q_in (m^3/s).
  /// Called for every volume at every right-hand side: φ and φ' share one evaluation.
  double pressure_rate(double volume, double volume_rate, double dp, double inflow) const {
    if (air_ == 0.0) return beta_ / volume * (inflow - (1.0 + dp / beta_) * volume_rate);
    const double liquid = 1.0 + dp / beta_;
    const double p = p0_ + dp;
    if (!(p > 0.0) || !(liquid > 0.0)) return kNaN;
    const double phi = 1.0 / (1.0 / liquid + air_ / p);
    const double dphi = phi * phi * (1.0 / (beta_ * liquid * liquid) + air_ / (p * p));
    return (inflow - phi * volume_rate) / (volume * dphi);
  }
  /// Reference volume W = V φ(δp) (m^3), the conserved quantity.
  double reference_volume(double volume, double dp) const { return volume * density_ratio(dp); }
  /// Elastic energy V ∫₀^δp x φ'(x) dx = V [δp φ(δp) − ∫₀^δp φ dx] (J), in closed form: φ is
  /// the ratio of (β+x)(p_0+x) to the linear (β+α p_atm) x + β (p_0 + α p_atm), whose integral is
  /// a quadratic plus a logarithm.
  double elastic_energy(double volume, double dp) const {
    if (air_ == 0.0) return volume * dp * dp / (2.0 * beta_);
    const double c1 = beta_ + air_, c0 = beta_ * (p0_ + air_);
    const double b1 = beta_ + p0_, b0 = beta_ * p0_;
    const double k = (b1 - c0 / c1) / c1;
    const double r = b0 - c0 * k;
    const double integral_phi = dp * dp / (2.0 * c1) + k * dp + r / c1 * std::log1p(c1 * dp / c0);
    return volume * (dp * density_ratio(dp) - integral_phi);
  }
  /// The small-signal compliance per unit volume at the static point, φ'(0) (1/Pa).
  double compressibility() const { return density_ratio_derivative(0.0); }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double beta_;
  double air_;  // α p_atm (Pa)
  double p0_;
};

}  // namespace hisnet::physical
