#pragma once
/// \file
/// One load case through the physical model: CVODE integration (cvode_solver.h), sampled
/// outputs, peak/RMS per output and a watch on every part's physical limits, so no run is ever
/// reported without saying when a part left its range.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "physical/cvode_solver.h"
#include "physical/excitation.h"
#include "physical/his_model.h"

namespace hisnet::physical {

/// Which physical limits make a design infeasible besides its parts' own (device travel,
/// cylinder stroke, accumulator bottom-out, always counted). Cavitation and tyre lift-off are
/// counted by default (docs/MODEL.md §9.2): a design that relies on a pressure the oil cannot
/// hold or on a tyre that pulls is not a design. `--allow-cavitation` / `--allow-lift-off` relax
/// them; they are flagged either way.
struct LimitPolicy {
  bool allow_cavitation = false;
  bool allow_lift_off = false;
};

/// Extremes of the limit quantities over a run, with the first time each limit was crossed
/// (negative when never).
struct LimitReport {
  double max_device_travel_ratio = 0.0;  ///< max |x|/x_max
  std::string device;                    ///< element of that maximum
  double travel_exceeded_at = -1.0;
  double min_liquid_volume = HUGE_VAL;  ///< accumulator V_L (m^3)
  double bottomed_at = -1.0;
  double min_pressure = HUGE_VAL;  ///< absolute (Pa)
  double cavitation_at = -1.0;
  double max_stroke_ratio = 0.0;  ///< max |Δ|/(s/2)
  double stroke_exceeded_at = -1.0;
  double min_tyre_load = HUGE_VAL;  ///< N
  double lift_off_at = -1.0;

  void add(double t, const LimitSample& s, const PhysicalHisModel& model);
  /// Human-readable flags, one per limit crossed ("" none).
  std::vector<std::string> flags(const PhysicalHisModel& model, const std::string& run) const;
  /// Largest normalised violation of a limit: device travel (|x|/x_max − 1), cylinder stroke
  /// (|Δ|/(s/2) − 1), accumulator bottom-out (−V_L,min/V_L0), and unless the policy allows them
  /// cavitation ((p_cav − p_min)/p_cav) and tyre lift-off (−min tyre load / static load);
  /// <= 0 when they hold.
  double violation(const PhysicalHisModel& model, const LimitPolicy& policy = {}) const;
  nlohmann::json to_json() const;
};

struct RunOptions {
  SolverOptions solver;
  bool trace = true;  ///< keep every sample of every output
  /// End the run at the first sample where a part has left its limits (violation() > 0):
  /// for optimisation, where such a design is infeasible anyway and the stiff end stops
  /// would cost thousands of steps. Assessment runs keep integrating through the stops.
  bool stop_at_limit = false;
  LimitPolicy policy;  ///< what stop_at_limit counts as a limit
  /// Extra observer at each sample (tests: energy, fluid volume).
  std::function<void(double t, const double* y, const ExcitationSample& in)> observe;
};

struct RunResult {
  std::string excitation;
  std::vector<double> time;                    ///< sample times (when traced)
  Eigen::MatrixXd outputs;                     ///< samples x kNumOutputs (when traced)
  std::array<double, kNumOutputs> peak_abs{};  ///< max |y| over the samples
  std::array<double, kNumOutputs> rms{};
  LimitReport limits;
  SolverStats stats;
  double seconds = 0.0;
  /// Time the run ended at a limit (stop_at_limit), negative when it covered the window.
  double stopped_at = -1.0;

  /// A traced output column by index.
  Eigen::VectorXd column(int output) const { return outputs.col(output); }
};

/// Integrates the model from static equilibrium over the excitation's window. Throws
/// SolverError (context names the design and load case) when CVODE fails.
RunResult simulate(const PhysicalHisModel& model, const Excitation& excitation,
                   const RunOptions& options, const std::string& context);

}  // namespace hisnet::physical
