#pragma once
/// \file
/// Single-wheel half-sine bump, the ride load case (docs/MODEL.md §5.1):
/// z_r(t) = h_b sin(pi v (t - t_0) / L_b) for t_0 <= t <= t_0 + L_b/v, else 0.

#include <nlohmann/json.hpp>

#include "runtime/numerics/input_history.h"

namespace hisnet::runtime {

enum class Wheel { kLeft, kRight };

struct BumpOptions {
  double height = 0.025;        ///< h_b (m), in (0, 0.5]; docs/MODEL.md §5.1 on why 25 mm
  double length = 1.0;          ///< L_b (m), in (0, 100]
  double speed = 10.0;          ///< v (m/s), in (0, 100]
  Wheel wheel = Wheel::kRight;  ///< wheel that crosses the bump; the other sees a flat road
  double start_time = 0.5;      ///< t_0 (s), in [0, 100]
  double duration = 3.0;        ///< window [0, duration] (s); must contain the whole bump

  /// Every field, for config hashes (runtime/load_cases/options_json.cpp); a test fails when a
  /// field is added without being written here.
  nlohmann::ordered_json to_json() const;
  /// Throws OptionError naming the option, its value and the allowed range.
  void validate() const;
};

class Bump {
 public:
  explicit Bump(const BumpOptions& options = {});

  const BumpOptions& options() const { return options_; }
  /// t_0 + L_b/v, the time the wheel leaves the bump.
  double end_time() const;
  /// z_r(t) (m).
  double profile(double t) const;
  /// Right-sided rate z_r'(t+) = h_b pi v/L_b cos(.) on [t_0, t_end), 0 elsewhere (m/s).
  double rate(double t) const;
  /// Left-sided rate z_r'(t-), nonzero on (t_0, t_end].
  double rate_left(double t) const;
  /// Half-car inputs [z_rL, z_rR, M_x] at t_k = k h, k = 0..floor(duration/h), with one-sided
  /// rates so the cubic hold is exact at the bump edges when they fall on samples.
  InputHistory input_history(double step = 1e-3) const;

 private:
  double phase(double t) const;  // (t - t_0) v / L_b, snapped to 0 and 1 within 1e-9
  BumpOptions options_;
};

}  // namespace hisnet::runtime
