#pragma once
/// \file
/// Parameters of the 7-DOF full car (docs/MODEL.md §2.1, issue 17): a rigid sprung body (heave,
/// roll, pitch) on four unsprung masses, with coil springs and tyres at each corner and one
/// double-acting HIS cylinder per corner. Left and right are alike on each axle; the front
/// axle's defaults are the half-car's (specs/parameters.json), so the full car's front axle is
/// today's case study.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

struct FullCarParameters {
  double m_s = 1100.0;     ///< sprung mass (kg)
  double I_x = 458.0;      ///< roll inertia about the CG (kg m^2)
  double I_y = 1850.0;     ///< pitch inertia about the CG (kg m^2)
  double a = 1.182;        ///< CG to the front axle (m)
  double b = 1.418;        ///< CG to the rear axle (m)
  double l_f = 0.75;       ///< CG to each front strut, laterally (m)
  double l_r = 0.75;       ///< CG to each rear strut, laterally (m)
  double m_uf = 40.0;      ///< each front unsprung mass (kg)
  double m_ur = 40.0;      ///< each rear unsprung mass (kg)
  double k_f = 25000.0;    ///< each front coil spring (N/m)
  double k_r = 20833.0;    ///< each rear coil spring (N/m)
  double k_tf = 200000.0;  ///< each front tyre's stiffness (N/m)
  double k_tr = 200000.0;  ///< each rear tyre's stiffness (N/m)
  double c_tf = 100.0;     ///< each front tyre's damping (N s/m)
  double c_tr = 100.0;     ///< each rear tyre's damping (N s/m)
  double D_b = 0.05;       ///< cylinder bore, every corner (m)
  double D_r = 0.02;       ///< rod diameter, every corner (m)
  double h_r = 0.45;       ///< CG height above the roll axis: M_x = m_s h_r a_y (m)
  double h_cg = 0.55;      ///< CG height above the ground: M_y = m_s h_cg a_x in braking (m)

  static FullCarParameters defaults() { return {}; }

  /// The full car whose front axle is the half-car p and whose rear axle carries the rest of
  /// the default car: m_s and I_x scaled by (a + b)/b from the axle's share, the rear spring for
  /// the front's ride frequency (k_r = k_f m_s,r / m_s,f). Needs l_L = l_R, k_L = k_R, ...
  /// (throws ParameterError naming the first asymmetric pair).
  static FullCarParameters with_front_axle(const VehicleParameters& p);

  /// Throws ParameterError naming the parameter, its value and the allowed range (every mass,
  /// inertia, length and tyre stiffness > 0; springs and dampings >= 0; 0 <= D_r < D_b).
  void validate() const;
  /// Every field by name (config hashes of the full car's study, study/config_hash.cpp).
  nlohmann::ordered_json to_json() const;

  double lower_area() const;  ///< pi D_b^2 / 4 (m^2)
  double upper_area() const;  ///< pi (D_b^2 - D_r^2) / 4 (m^2)
  double wheelbase() const { return a + b; }
};

}  // namespace hisnet::runtime
