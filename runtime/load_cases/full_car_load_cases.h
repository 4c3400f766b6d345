#pragma once
/// \file
/// The load cases of the 7-DOF full car (docs/MODEL.md §5.7, issue 17) as input histories of
/// its inputs [z_rFL, z_rFR, z_rRL, z_rRR, M_x, M_y] (runtime/vehicle/full_car_port_model.h):
/// a single-wheel bump at any corner (the rear wheel on its side may follow it a wheelbase
/// later), the fishhook's roll moment, and braking's pitch moment.

#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/numerics/input_history.h"
#include "runtime/vehicle/full_car_port_model.h"

namespace hisnet::runtime {

/// The bump of `options` (its `wheel` is ignored) under `corner`. With `rear_follows` and a
/// front corner, the rear wheel on the same side meets the same bump (a + b)/v later (a bump
/// across the lane); the window then grows, if needed, to hold it and 1 s after. Throws
/// OptionError for invalid options.
InputHistory full_car_bump(const BumpOptions& options, full_car::Corner corner, bool rear_follows,
                           const FullCarParameters& p, double step);

/// The fishhook's roll moment M_x = m_s h_r a_y with the full car's m_s and h_r (the lateral
/// acceleration from options' bicycle model, docs/MODEL.md §5.2).
InputHistory full_car_fishhook(const FishhookOptions& options, const FullCarParameters& p,
                               double step);

/// Straight-line braking: a_x ramps from 0 at start_time to -deceleration_g g over ramp and is
/// held, M_y = m_s h_cg a_x (the pitch centre at the ground, no anti-dive geometry): the body
/// pitches nose down (phi < 0).
struct BrakingOptions {
  double deceleration_g = 0.8;  ///< in (0, 2]
  double start_time = 0.5;      ///< s, in [0, 100]
  double ramp = 0.3;            ///< s, in (0, 10]
  double duration = 3.0;        ///< s; must exceed start_time + ramp
  double gravity = 9.81;        ///< m/s^2
  void validate() const;        ///< throws OptionError naming the option
};
/// Exact step means where a ramp corner falls inside a step (InputHistory::mean).
InputHistory full_car_braking(const BrakingOptions& options, const FullCarParameters& p,
                              double step);

/// Road warp (articulation): FL and RR rise by w(t), FR and RL fall by w(t), w ramping
/// linearly from 0 at start_time to `amplitude` over `ramp` and held, as over a diagonal ditch
/// taken slowly. A cross-axle HIS adds no warp stiffness (docs/MODEL.md §3.8).
struct WarpOptions {
  double amplitude = 0.05;  ///< m, in (0, 0.5]
  double start_time = 0.5;  ///< s, in [0, 100]
  double ramp = 1.0;        ///< s, in (0, 100]
  double duration = 4.0;    ///< s; must exceed start_time + ramp
  void validate() const;    ///< throws OptionError naming the option
};
/// Exact step means where a ramp corner falls inside a step (InputHistory::mean).
InputHistory full_car_warp(const WarpOptions& options, double step);

/// The four-wheel ISO 8608 road (docs/MODEL.md §5.7): two independent tracks through
/// track_filter(road), the left one under FL and, a wheelbase later ((a + b)/v), under RL, the
/// right one under FR and RR. The stationary RMS of every output of ss (a full-car state space,
/// full_car::kOutputNames order), the wheelbase delay exact (runtime::stationary_variances).
/// Throws OptionError for invalid road options and ModelError when ss is not stable.
Eigen::VectorXd full_car_road_rms(const StateSpace& ss, const FullCarParameters& p,
                                  const RoughRoadOptions& road);

}  // namespace hisnet::runtime
