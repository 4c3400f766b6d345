#pragma once
/// \file
/// ISO 8608 random road (docs/MODEL.md §5.3), an extra assessment case: two independent tracks,
/// each a sum of cosines with seeded random phases and amplitudes from the displacement PSD
/// G_d(n) = G_d(n_0) (n/n_0)^-2.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string_view>
#include <vector>

#include "runtime/numerics/input_history.h"
#include "runtime/numerics/stationary_variance.h"

namespace hisnet::runtime {

enum class RoadClass { kA, kB, kC, kD, kE, kF, kG, kH };

/// "A".."H" (case-insensitive); throws OptionError listing the classes otherwise.
RoadClass parse_road_class(std::string_view text);
/// Geometric-mean G_d(n_0) of the class (m^3): A 16e-6, B 64e-6, ... H 262144e-6.
double road_class_psd(RoadClass road_class);

struct RoughRoadOptions {
  RoadClass road_class = RoadClass::kC;
  double speed = 20.0;     ///< v (m/s)
  double duration = 10.0;  ///< T (s); the profile has period T
  std::uint64_t seed = 1;  ///< std::mt19937_64 seed of the phases
  double n_min = 0.011;    ///< lowest spatial frequency (cycle/m)
  double n_max = 2.83;     ///< highest spatial frequency (cycle/m)
  double n_ref = 0.1;      ///< n_0 (cycle/m)

  void validate() const;  ///< throws OptionError
  /// Every field (runtime/load_cases/options_json.cpp).
  nlohmann::ordered_json to_json() const;
};

/// z(t) = sum_k A_k cos(2 pi n_k v t + phi_k), n_k = k dn with dn = 1/(v T), so every component
/// completes whole cycles in the window; A_k^2/2 is the PSD integral over the component's bin
/// [n_k - dn/2, n_k + dn/2] clipped to [n_min, n_max]. Hence the variance over one period is
/// exactly G_d(n_0) n_0^2 (1/n_min - 1/n_max). Phases: left track first, then right.
class RoughRoad {
 public:
  struct Component {
    double n;          ///< spatial frequency (cycle/m)
    double amplitude;  ///< A_k (m)
    double phase_left;
    double phase_right;
  };

  explicit RoughRoad(const RoughRoadOptions& options = {});

  const RoughRoadOptions& options() const { return options_; }
  const std::vector<Component>& components() const { return components_; }
  /// G_d(n) (m^3).
  double psd(double n) const;
  /// Variance of each track, sum A_k^2/2 (m^2).
  double variance() const;
  /// Track 0 = left, 1 = right: z_r(t) (m) and z_r'(t) (m/s), evaluated directly.
  double profile(int track, double t) const;
  double rate(int track, double t) const;
  /// Half-car inputs [z_rL, z_rR, M_x = 0] at t_k = k h, k = 0..floor(T/h).
  InputHistory input_history(double step = 1e-3) const;

 private:
  RoughRoadOptions options_;
  std::vector<Component> components_;
};

/// The same road as filtered white noise, for stationary (RMS) objectives (docs/MODEL.md §5.6):
/// corners a = 2 pi n_min v and b = 2 pi n_max v, and W = 2 pi^2 G_d(n_0) n_0^2 v, so that
/// between the corners the rate's one-sided spectrum 2 W equals ISO 8608's
/// (2 pi f)^2 G_d(f / v) / v = 4 pi^2 G_d(n_0) n_0^2 v. Seed and duration play no part.
/// Validates the options (OptionError).
TrackFilter track_filter(const RoughRoadOptions& options);

}  // namespace hisnet::runtime
