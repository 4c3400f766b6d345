#pragma once
/// \file
/// NHTSA fishhook manoeuvre turned into a roll moment on the sprung mass (docs/MODEL.md §5.2):
/// handwheel profile -> road-wheel angle (steering ratio) -> linear bicycle model, integrated
/// exactly -> lateral acceleration clipped at the tyre limit -> M_x = m_s h_r a_y.

#include <nlohmann/json.hpp>

#include <array>
#include <vector>

#include <Eigen/Dense>

#include "runtime/load_cases/bicycle_model.h"
#include "runtime/numerics/input_history.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

struct FishhookOptions {
  BicycleModelOptions vehicle;            ///< bicycle model at U = 22.35 m/s (50 mph)
  double steering_scalar = 6.5;           ///< SS: A_sw = SS delta_0.3g (NHTSA)
  double reference_acceleration_g = 0.3;  ///< delta_ref gives this steady a_y (g)
  double steering_rate = 720.0;           ///< handwheel ramps (deg/s)
  double dwell = 0.25;                    ///< at +A_sw (s), "Fishhook 1a" fixed dwell
  double hold = 3.0;                      ///< at -A_sw (s)
  double return_rate = 720.0;             ///< back to 0 (deg/s); docs/MODEL.md leaves it open
  double steering_ratio = 16.0;           ///< handwheel/road-wheel angle
  double start_time = 0.5;                ///< steering starts (s); docs/MODEL.md leaves it open
  double acceleration_limit_g = 0.8;      ///< |a_y| clip, tyre saturation (g)
  double duration = 8.0;                  ///< window [0, duration] (s)
  double gravity = 9.80665;               ///< g (m/s^2)

  /// Every field, for config hashes (runtime/load_cases/options_json.cpp); a test fails when a
  /// field is added without being written here.
  nlohmann::ordered_json to_json() const;
  void validate() const;  ///< throws OptionError
};

class Fishhook {
 public:
  explicit Fishhook(const FishhookOptions& options = {});

  const FishhookOptions& options() const { return options_; }
  const BicycleModel& bicycle() const { return bicycle_; }

  /// Handwheel angle giving reference_acceleration_g in steady state (deg): i_s a_ref / gain.
  double reference_handwheel_angle_deg() const;
  /// A_sw = SS * reference_handwheel_angle_deg() (deg).
  double amplitude_deg() const;
  /// Corners of the piecewise-linear handwheel profile (s): start, +A reached, dwell end,
  /// -A reached, hold end, back at 0.
  const std::array<double, 6>& breakpoints() const { return breakpoints_; }

  /// Handwheel angle (deg) and its right-/left-sided rates (deg/s).
  double handwheel_angle(double t) const;
  double handwheel_rate(double t, bool left_sided = false) const;
  /// Road-wheel angle delta = handwheel / i_s (rad).
  double road_wheel_angle(double t) const;

  /// Exact bicycle state [v_y, r] at t (piecewise-linear steer, block matrix exponential).
  Eigen::Vector2d bicycle_state(double t) const;
  /// Unclipped linear a_y(t) and its one-sided rate.
  double linear_lateral_acceleration(double t) const;
  double linear_lateral_acceleration_rate(double t, bool left_sided = false) const;
  /// a_y clipped to +-acceleration_limit_g g, and its one-sided rate (0 while clipped).
  double lateral_acceleration(double t) const;
  double lateral_acceleration_rate(double t, bool left_sided = false) const;

  /// Times in (0, duration) where M_x has a kink: the handwheel corners and the instants where
  /// |a_y| reaches or leaves the tyre limit, sorted.
  std::vector<double> kinks(double duration) const;

  /// Half-car inputs [z_rL, z_rR, M_x] at t_k = k h, with the exact step means of the steps
  /// that hold a kink (InputHistory::mean), M_x = m_s h_r a_y (positive a_y = to the
  /// left, which rolls the body to the right, i.e. lifts the left side: theta > 0).
  InputHistory input_history(const VehicleParameters& p, double step = 1e-3) const;

 private:
  // Segment 0 is [0, start), 1..5 the ramps and holds, 6 is [back at 0, inf).
  int segment(double t, bool left_sided) const;
  Eigen::Vector2d propagate(int seg, double t) const;
  FishhookOptions options_;
  BicycleModel bicycle_;
  double amplitude_deg_;
  std::array<double, 6> breakpoints_;
  std::array<double, 7> segment_start_;      // s
  std::array<double, 7> angle_at_start_;     // handwheel (deg)
  std::array<double, 7> slope_;              // handwheel rate (deg/s)
  std::array<Eigen::Vector2d, 7> state_at_;  // bicycle state at the segment start
};

}  // namespace hisnet::runtime
