#pragma once
/// \file
/// The optimiser's objective and constraint for one model (docs/MODEL.md §5): J from the bump's
/// total right strut force F_R (or another output, or an RMS on the ISO 8608 road), and the peak
/// roll angle over the fishhook.

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/metrics.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

/// Most samples of one load case's histories (the window over the step): 1e6, ~100 MB of
/// input and response histories; the smallest step is the longer window over it.
inline constexpr double kMaxSamples = 1e6;

/// The load case J is measured over: the single-wheel bump (the paper's), or the ISO 8608 rough
/// road on both tracks, where J is the output's stationary RMS (docs/MODEL.md §5.6).
enum class RideCase { kBump, kRoughRoad };

struct CostOptions {
  BumpOptions bump;
  FishhookOptions fishhook;
  /// h (s). 2 ms: with the continuous-time peaks (docs/MODEL.md §5.4) J and the peak roll
  /// agree with a 0.2 ms run to 1e-7 (docs/BENCHMARKS.md), at half the cost of 1 ms.
  double step = 2e-3;
  HoldOrder hold = HoldOrder::kCubicHermite;  ///< input interpolation
  CostNorm norm = CostNorm::kPeak;            ///< J = peak |F_R| (default) or RMS F_R
  /// The bump output J measures (docs/MODEL.md §5.1): F_R, the paper's (default), or another
  /// ride objective: the other strut's force F_L, a tyre's dynamic force F_tR / F_tL, a
  /// suspension travel Delta_R / Delta_L, the body's vertical acceleration zdd_s or heave z_s
  /// (cost_outputs()). Written to the JSON only when it is not F_R, so studies of F_R keep their
  /// config hashes.
  half_car::Output output = half_car::kFR;
  /// Over the bump (default) or the rough road; the road's J needs norm kRms. Written to the
  /// JSON (with `road`) only for the road, so bump studies keep their config hashes.
  RideCase ride = RideCase::kBump;
  /// The road of RideCase::kRoughRoad: class, speed and band (seed and duration play no part).
  RoughRoadOptions road;
  /// Every field, for config hashes (runtime/load_cases/options_json.cpp); a test fails when a
  /// field is added without being written here.
  nlohmann::ordered_json to_json() const;

  /// The one range check of these options (every layer that takes CostOptions calls it):
  /// the bump's and the fishhook's own validate(), for the road its validate(), norm kRms
  /// ("cost.norm") and an output other than z_s ("cost.output"), and step h in [window /
  /// kMaxSamples, 0.1] s
  /// ("cost.step"; window: the longer of the bump's and the fishhook's durations).
  /// Throws OptionError (name, value, allowed range).
  void validate() const;
};

/// Where J is measured, for reports: "the bump", or "the ISO 8608 class C road at 20 m/s".
std::string ride_case_description(const CostOptions& options);

/// The two road inputs [z_rL, z_rR] of a half-car state space (ModelError when absent).
std::array<Eigen::Index, 2> road_inputs(const StateSpace& ss);

/// The outputs CostOptions::output may name, in half_car::Output order.
const std::vector<half_car::Output>& cost_outputs();
/// The output of a name ("F_tR"); throws OptionError ("cost.output", the value, the allowed
/// names) for any other.
half_car::Output cost_output_named(std::string_view name);

enum class CostStatus { kOk, kUnstable, kNonFinite };

struct CostResult {
  CostStatus status = CostStatus::kOk;
  std::string message;     ///< empty when kOk
  double J = 0.0;          ///< ride cost (unit of the output); +inf unless kOk
  double peak_roll = 0.0;  ///< max |theta| over the fishhook (rad); +inf unless kOk

  bool ok() const { return status == CostStatus::kOk; }
};

/// Reusable buffers of one evaluation thread.
struct CostWorkspace {
  ChannelWorkspace channel;
};

/// Binds the two load cases once (input samples, hold coefficients, M_x = m_s h_r a_y with the
/// given vehicle), then evaluates models quickly: per model one discretisation of the two needed
/// input columns (bump wheel, M_x) and two single-output runs (F_R, theta); on the rough road
/// J is a Lyapunov solve instead of the bump run, and only M_x's column is discretised. The model
/// must use the half-car names (inputs z_rL/z_rR/M_x, outputs F_R/theta). Thread-safe when each
/// thread passes its own workspace.
class CostEvaluator {
 public:
  explicit CostEvaluator(const VehicleParameters& vehicle, const CostOptions& options = {});

  const CostOptions& options() const { return options_; }

  /// (J, peak_roll); status kUnstable / kNonFinite with a message instead of NaN.
  CostResult evaluate(const StateSpace& ss, CostWorkspace& workspace) const;
  CostResult evaluate(const StateSpace& ss) const;

 private:
  CostOptions options_;
  ChannelInput bump_input_;
  ChannelInput roll_input_;
  TrackFilter road_filter_;  ///< RideCase::kRoughRoad only
};

}  // namespace hisnet::runtime
