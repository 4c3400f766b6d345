#pragma once
/// \file
/// The design study's cost and constraints for one state space (docs/MODEL.md §5): J from the bump's
/// total right strut force F_R (peak or RMS), and the *signed* extremes of the roll angle over
/// the fishhook. The roll constraint peak |theta| <= theta_ref is the max of two smooth
/// functions, max_t theta and -min_t theta; its kink (where the two extremes trade places) is
/// typically where the optimum sits, so the optimiser gets the two smooth constraints
/// separately (runtime::CostEvaluator reports only peak |theta|).

#include <string>

#include "runtime/cost_evaluator.h"
#include "runtime/parameters.h"
#include "runtime/response_channel.h"
#include "runtime/state_space.h"

namespace hisnet::optimization {

struct DesignCost {
  bool ok = false;
  std::string message;     ///< why not ok (unstable, non-finite)
  double J = 0.0;          ///< N
  double force_max = 0.0;  ///< max_t F_R (N); J = max(force_max, -force_min) for the peak norm
  double force_min = 0.0;  ///< min_t F_R (N)
  double roll_max = 0.0;   ///< max_t theta (rad)
  double roll_min = 0.0;   ///< min_t theta (rad)

  double peak_roll() const { return roll_max > -roll_min ? roll_max : -roll_min; }
};

/// Binds the bump and fishhook once (as runtime::CostEvaluator does) and evaluates models.
/// Thread-safe when each thread passes its own workspace.
class DesignEvaluator {
 public:
  DesignEvaluator(const runtime::VehicleParameters& vehicle, const runtime::CostOptions& options);

  const runtime::CostOptions& options() const { return options_; }
  DesignCost evaluate(const runtime::StateSpace& ss, runtime::ChannelWorkspace& workspace) const;
  /// The same with the poles of ss already computed (runtime::poles), as the design loop has
  /// them for its pole-magnitude check.
  DesignCost evaluate(const runtime::StateSpace& ss, const Eigen::VectorXcd& sorted_poles,
                      runtime::ChannelWorkspace& workspace) const;

 private:
  runtime::CostOptions options_;
  runtime::ChannelInput bump_input_;
  runtime::ChannelInput roll_input_;
};

}  // namespace hisnet::optimization
