#pragma once
/// \file
/// Linear 2-DOF bicycle (single-track) model that turns steering into lateral acceleration for
/// the fishhook roll moment (docs/MODEL.md §5.2). ISO axes: y and positive steer to the left.

#include <nlohmann/json.hpp>

#include <Eigen/Dense>

namespace hisnet::runtime {

struct BicycleModelOptions {
  double mass = 1500.0;                      ///< m (kg)
  double yaw_inertia = 2500.0;               ///< I_z (kg m^2)
  double front_axle_distance = 1.2;          ///< a, CG to front axle (m)
  double rear_axle_distance = 1.5;           ///< b, CG to rear axle (m)
  double front_cornering_stiffness = 120e3;  ///< C_f, axle (N/rad)
  double rear_cornering_stiffness = 140e3;   ///< C_r, axle (N/rad)
  double speed = 22.35;                      ///< U (m/s), 50 mph

  /// Every field, for config hashes (runtime/load_cases/options_json.cpp); a test fails when a
  /// field is added without being written here.
  nlohmann::ordered_json to_json() const;
  void validate() const;  ///< throws OptionError
};

/// States x = [v_y, r]; input road-wheel angle delta (rad):
///   m (v_y' + U r) = F_yf + F_yr,  I_z r' = a F_yf - b F_yr,
///   F_yf = C_f (delta - (v_y + a r)/U),  F_yr = -C_r (v_y - b r)/U,
///   a_y = v_y' + U r = C_ay x + D_ay delta.
class BicycleModel {
 public:
  explicit BicycleModel(const BicycleModelOptions& options = {});

  const BicycleModelOptions& options() const { return options_; }
  const Eigen::Matrix2d& A() const { return A_; }
  const Eigen::Vector2d& B() const { return B_; }
  const Eigen::RowVector2d& C_ay() const { return C_ay_; }
  double D_ay() const { return D_ay_; }

  /// K = m/L (b/C_f - a/C_r), L = a + b (rad per m/s^2).
  double understeer_gradient() const;
  /// Steady-state a_y/delta = -C_ay A^-1 B + D_ay ((m/s^2)/rad); equals U^2/(L + K U^2).
  double steady_state_gain() const;
  /// a_y for a state and steer.
  double lateral_acceleration(const Eigen::Vector2d& x, double delta) const;

 private:
  BicycleModelOptions options_;
  Eigen::Matrix2d A_;
  Eigen::Vector2d B_;
  Eigen::RowVector2d C_ay_;
  double D_ay_;
};

}  // namespace hisnet::runtime
