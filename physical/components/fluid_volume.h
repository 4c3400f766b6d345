#pragma once
/// \file
/// Compressible fluid volume (cylinder chambers, pipeline nodes, junctions; docs/MODEL.md §4, §9).
///
/// With the linear density model of components/fluid.h, a volume V(t) at gauge deviation
/// δp = p − p_0 holds the reference volume W = V (1 + δp/β_e) of liquid; conservation of mass
/// with reference-volume inflow Q_in gives dW/dt = Q_in, i.e.
///
///   dδp/dt = (β_e / V) [ Q_in − (1 + δp/β_e) dV/dt ].
///
/// Small-signal compliance V/β_e (docs/MODEL.md §4 "fluid volume"). Stored (elastic) energy used by
/// the energy audit: V δp² / (2 β_e). Source: Rabie, Fluid Power Engineering (2009) ch. 3;
/// Hopsan HydraulicVolume; Simscape "Constant Volume Chamber (IL)".

namespace hisnet::physical {

/// dδp/dt of a volume V (m^3) changing at dV/dt (m^3/s), at δp (Pa), with inflow Q_in (m^3/s).
inline double volume_pressure_rate(double volume, double volume_rate, double dp, double inflow,
                                   double bulk_modulus) {
  return bulk_modulus / volume * (inflow - (1.0 + dp / bulk_modulus) * volume_rate);
}

/// Reference volume W = V (1 + δp/β_e) (m^3), the conserved quantity.
inline double reference_volume(double volume, double dp, double bulk_modulus) {
  return volume * (1.0 + dp / bulk_modulus);
}

/// V δp² / (2 β_e) (J).
inline double volume_elastic_energy(double volume, double dp, double bulk_modulus) {
  return volume * dp * dp / (2.0 * bulk_modulus);
}

}  // namespace hisnet::physical
