#pragma once
/// \file
/// The physical stage's objective and constraint (docs/MODEL.md §5, §9): J = peak |F_R| (or RMS)
/// over the single-wheel bump, and the peak |θ| over the fishhook, both from the nonlinear
/// model; plus the parts' limit watch (device travel, cylinder stroke, accumulator bottom-out,
/// cavitation) so an optimiser can treat a design that leaves its limits as infeasible.

#include <string>
#include <vector>

#include "physical/branch_design.h"
#include "physical/excitation.h"
#include "physical/physical_parameters.h"
#include "physical/simulation.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/numerics/metrics.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::physical {

/// The solver settings the physical stage uses: BDF limited to order 2 (A-stable; higher
/// orders go unstable on the lightly damped fluid-column modes and need ~20x more steps),
/// rtol 1e-4, pressure atol 100 Pa (docs/BENCHMARKS.md "Physical stage" has the trade-off).
SolverOptions stage_solver_options();

struct PhysicalCostOptions {
  runtime::BumpOptions bump;
  runtime::FishhookOptions fishhook;
  runtime::CostNorm norm = runtime::CostNorm::kPeak;
  SolverOptions solver = stage_solver_options();
  /// End a run when a part leaves its limits (see RunOptions::stop_at_limit).
  bool stop_at_limit = true;
  /// Whether cavitation and tyre lift-off make a design infeasible (default: they do).
  LimitPolicy policy;

  /// Every field (physical/options_json.cpp), for the physical study's config hash.
  nlohmann::ordered_json to_json() const;
};

struct PhysicalCostResult {
  bool ok = false;
  std::string message;     ///< why not ok (solver failure or invalid parameters)
  double J = 0.0;          ///< N (+inf unless ok)
  double peak_roll = 0.0;  ///< rad (+inf unless ok)
  /// LimitReport::violation over both runs (<= 0: limits held); when a run was ended at a
  /// limit (stop_at_limit) it is at least 0.01 + the fraction of that window left.
  double violation = 0.0;
  bool stopped_at_limit = false;  ///< J / peak roll cover only part of a window
  std::vector<std::string> flags;
  LimitReport bump_limits, fishhook_limits;
  double peak_branch_flow = 0.0;      ///< max |Q_b| over the bump, both pipelines (m^3/s)
  double peak_upper_port_flow = 0.0;  ///< max |leg flow| at the upper chambers (m^3/s)
  double peak_lower_port_flow = 0.0;  ///< max |leg flow| at the lower chambers (m^3/s)
  SolverStats bump_stats, fishhook_stats;
  double seconds = 0.0;
};

/// Binds the vehicle and the two load cases once; evaluate() builds the model for a parameter
/// set and branch and runs both cases. Thread-safe (each call has its own model and solver).
class PhysicalCostEvaluator {
 public:
  PhysicalCostEvaluator(const runtime::VehicleParameters& vehicle,
                        const PhysicalCostOptions& options = {});

  const PhysicalCostOptions& options() const { return options_; }
  const runtime::VehicleParameters& vehicle() const { return vehicle_; }

  /// Never throws for a model that cannot be built or integrated: ok = false and message
  /// (the parameter error, or SolverError's time, state and CVODE message).
  PhysicalCostResult evaluate(const PhysicalParameters& params, const BranchDesign& branch,
                              const std::string& label) const;

 private:
  runtime::VehicleParameters vehicle_;
  PhysicalCostOptions options_;
  BumpExcitation bump_;
  FishhookExcitation fishhook_;
};

}  // namespace hisnet::physical
