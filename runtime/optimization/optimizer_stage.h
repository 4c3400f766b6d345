#pragma once
/// \file
/// The stages of optimize() behind one interface (docs/DESIGN.md "The optimiser"): a global
/// stage runs once from the initial point, a local stage once per start point. Global:
/// GN_ISRES, AUGLAG over GN_DIRECT_L or GN_CRS2_LM, a Latin-hypercube sample, none
/// (optimizer_global_stages.cpp). Local: LN_COBYLA, LN_SBPLX on the exact penalty, LD_SLSQP,
/// LD_CCSAQ, each derivative-free or gradient one in epigraph form when the objective has
/// parts, none (optimizer_local_stages.cpp). Internal to hisnet_optimization.

#include <nlopt.h>

#include <memory>
#include <string>
#include <vector>

#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/optimizer_run.h"

namespace hisnet::optimization {

/// Where and how long one stage runs.
struct StageStart {
  std::vector<double> u;  ///< start point in the unit box
  int evaluations = 0;    ///< the stage's share of the budget
  double step = 0.0;      ///< initial step in u (local stages)
  bool refine = false;    ///< the last polish from the best point (named "... refine")
};

/// What one stage run returned.
struct StageOutcome {
  std::string algorithm;  ///< StageReport::algorithm, e.g. "GN_ISRES", "LD_SLSQP(epigraph)"
  nlopt_result result = NLOPT_FAILURE;
  std::string errmsg;  ///< NLopt's message with a failure
  /// NLOPT_FAILURE ends this run, not the optimisation: SLSQP and CCSAQ end some runs with it
  /// (e.g. SLSQP's "positive directional derivative in the line search" near a kink of the
  /// peak cost); their best points were recorded.
  bool failure_is_soft = false;
};

/// One stage. Every evaluation goes through the run, which records the best points.
class Stage {
 public:
  virtual ~Stage() = default;
  /// false for the "none" stages, which are skipped (no StageReport).
  virtual bool active() const { return true; }
  virtual StageOutcome run(OptimizationRun& run, const StageStart& start) const = 0;
};

/// The stage for OptimizerOptions::global.
std::unique_ptr<Stage> make_global_stage(const OptimizerOptions& options);
/// The stage for OptimizerOptions::local (epigraph form with objective parts, except SBPLX).
std::unique_ptr<Stage> make_local_stage(const OptimizerOptions& options);

// ----- NLopt plumbing shared by the stages ------------------------------------------------

using OptHandle = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

/// An NLopt object of algorithm a in n variables; bounds the unit box unless unit_box is false.
OptHandle make_opt(nlopt_algorithm a, unsigned n, bool unit_box = true);

/// The run's constraints (and the epigraph's, in epigraph mode) as one vector constraint.
void add_constraints(nlopt_opt o, OptimizationRun& run);

/// Runs o from x with at most max_eval evaluations and the run's remaining time; o is
/// force-stopped when the run stops. x is NLopt's to change (and ignored afterwards).
StageOutcome run_nlopt(OptimizationRun& run, nlopt_opt o, std::vector<double> x, int max_eval,
                       std::string algorithm);

}  // namespace hisnet::optimization
