#pragma once
/// \file
/// Fixed-step simulation of a StateSpace from rest by exact discretisation (docs/MODEL.md §10).

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/input_history.h"
#include "runtime/numerics/state_space.h"

namespace hisnet::runtime {

struct SimulationOptions {
  double step = 1e-3;                         ///< h (s); must equal InputHistory::step
  HoldOrder hold = HoldOrder::kCubicHermite;  ///< input interpolation between samples
};

enum class SimulationStatus { kOk, kUnstable, kNonFinite };

struct SimulationResult {
  SimulationStatus status = SimulationStatus::kOk;
  std::string message;                    ///< empty when kOk
  std::vector<double> time;               ///< t_k = k h
  Eigen::MatrixXd outputs;                ///< samples x outputs, y(t_k) with x(0) = 0
  std::vector<std::string> output_names;  ///< = ss.output_names
  /// Per output, the extremes of the continuous-time response (docs/MODEL.md §5.4): one-sided
  /// limits at input kinks and the inter-sample extremum; y = 0 at rest before t_0 counts.
  Eigen::VectorXd max, min;

  bool ok() const { return status == SimulationStatus::kOk; }
};

/// Simulates from x(0) = 0 over the samples of history, returning every output at every t_k.
/// status is kUnstable (message names the rightmost pole) when the model is not asymptotically
/// stable, kNonFinite (message names the first bad output and time) when an output overflows.
/// Throws ModelError/OptionError for inconsistent shapes, steps or options.
SimulationResult simulate(const StateSpace& ss, const InputHistory& history,
                          const SimulationOptions& options = {});

}  // namespace hisnet::runtime
