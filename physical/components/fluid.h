#pragma once
/// \file
/// Hydraulic fluid properties shared by every component (docs/MODEL.md §6.3: mineral oil,
/// rho = 870 kg/m^3, nu = 20 cSt, effective bulk modulus 1.2 GPa).
///
/// Density model (used by the chamber and node volumes, components/fluid_volume.h): linear in
/// the gauge pressure about the static system pressure p_0,
///   rho(p) = rho_0 (1 + (p - p_0)/beta_e),
/// so a volume V at pressure p holds the "reference volume" V (1 + (p - p_0)/beta_e) of liquid at
/// p_0. All flows in the physical model are reference-volume flows (mass flow / rho_0); the
/// orifice and pipe laws use rho_0. Source: the standard lumped-volume hydraulic model, e.g.
/// M. G. Rabie, Fluid Power Engineering (2009) ch. 3; Simscape "Isothermal Liquid" properties.

#include <string_view>

namespace hisnet::physical {

struct FluidProperties {
  double density = 870.0;              ///< rho_0 (kg/m^3), (100, 3000]
  double kinematic_viscosity = 20e-6;  ///< nu (m^2/s), [1e-7, 1e-2]
  double bulk_modulus = 1.2e9;         ///< effective beta_e (Pa), [1e6, 1e10]
  /// α: volume fraction of entrained air at atmospheric pressure (-), [0, 0.1]; 0 for pure
  /// liquid. Its compliance (components/fluid_volume.h) makes the effective bulk modulus collapse
  /// near zero absolute pressure. Default 0.005, Simscape's isothermal-liquid default.
  double entrained_air_fraction = 0.005;

  /// mu = rho nu (Pa s).
  double dynamic_viscosity() const { return density * kinematic_viscosity; }

  /// Throws runtime::ParameterError naming "<prefix>density" etc., value and range.
  void validate(std::string_view prefix = "") const;
};

}  // namespace hisnet::physical
