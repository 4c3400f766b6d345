#pragma once
/// \file
/// A defensive wrapper around NLopt (docs/PEER_LESSONS.md §6, §9 lesson 9) for problems of the
/// shape "a few positive physical values spanning decades, one objective, one or a few
/// inequality constraints, all from one (expensive, possibly failing) evaluation":
///
///   minimise f(x)  subject to  g(x) <= 0, g_extra_k(x) <= 0,  lo_i <= x_i <= hi_i,
///   0 < lo_i < hi_i.
///
/// Each x_i is optimised in log space, normalised to u_i = log(x_i/lo_i)/log(hi_i/lo_i) in [0,1].
/// A global stage (GN_ISRES with the constraint, or AUGLAG over GN_DIRECT_L / GN_CRS2_LM) is
/// followed by local polishes (LN_COBYLA with the constraint, LD_SLSQP / LD_CCSAQ on exact
/// gradients, or LN_SBPLX on an exact penalty) from several distinct good points. What NLopt
/// returns is never trusted:
///   * the best *feasible* point is recorded inside the callback, over every stage;
///   * that point is re-evaluated after NLopt returns (feasibility re-checked);
///   * every exception of the callback is caught, stops NLopt (force_stop) and becomes
///     OptimizeStatus::kObjectiveFailed with its message;
///   * an evaluation that is not ok (e.g. an unstable model) or not finite is passed to NLopt as
///     a finite penalty (never NaN) and counted as infeasible;
///   * every NLopt result code is mapped to an OptimizeStatus and a message;
///   * maxeval, maxtime and tolerances are always set, and the total number of evaluations never
///     exceeds OptimizerOptions::max_evaluations;
///   * random stages are seeded (nlopt_srand, thread-local in NLopt) from OptimizerOptions::seed:
///     the same seed gives the same result, on any thread.
/// f and g should be scaled to O(1) by the caller (the failure penalties are O(1e6)).
///
/// The implementation is in parts (docs/DESIGN.md "The optimiser"): optimizer_run.h (the state
/// shared by the stages), optimizer_stage.h (the stages behind one interface), optimizer_starts.h
/// (the local starts), optimizer_status.h (the final status), optimizer_presets.h (named
/// settings).

#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace hisnet::optimization {

/// One design variable: a positive physical value with its box bounds.
struct Variable {
  std::string name;
  double lower = 0.0;    ///< > 0
  double upper = 0.0;    ///< > lower
  double initial = 0.0;  ///< start of the global stage; 0 = geometric mid-point of the bounds
};

/// One evaluation of the problem at a point x (physical values, in Variable order).
struct Evaluation {
  Evaluation() = default;
  Evaluation(double f_, double g_, bool ok_ = true, std::string message_ = {},
             std::vector<double> g_extra_ = {})
      : f(f_), g(g_), ok(ok_), message(std::move(message_)), g_extra(std::move(g_extra_)) {}

  double f = 0.0;       ///< objective (minimised)
  double g = 0.0;       ///< constraint value; feasible when g <= feasibility_tolerance
  bool ok = true;       ///< false: the point could not be evaluated (counted as infeasible)
  std::string message;  ///< why not ok (kept for the report)
  /// Further constraints, each feasible when <= feasibility_tolerance; exactly
  /// OptimizerOptions::extra_constraints of them at every ok point (ignored when not ok). Split a
  /// max of smooth functions (e.g. max(a, b) <= 0) into its parts: local search copes far better
  /// with two smooth constraints than with one kinked one.
  std::vector<double> g_extra;
  /// With OptimizerOptions::objective_parts = m > 0: the m smooth parts whose maximum is the
  /// objective (f is then taken as their maximum). Local COBYLA stages minimise it in epigraph
  /// form, min t s.t. part_i <= t, so a kink where two parts trade places is a vertex the linear
  /// models represent exactly, not a crease the search stalls on.
  std::vector<double> f_parts;
  /// Filled only by OptimizerOptions::evaluate_with_gradient (gradient-based local stages):
  /// d/dx of f (or, with objective parts, of each part), of g and of each g_extra entry, with
  /// respect to the physical x in Variable order. Sizes: df n (no parts), df_parts parts x n,
  /// dg n, dg_extra extra x n.
  std::vector<double> df;
  std::vector<std::vector<double>> df_parts;
  std::vector<double> dg;
  std::vector<std::vector<double>> dg_extra;
};

/// Evaluates f and g together. May throw: the optimisation then stops with kObjectiveFailed.
using EvaluationFunction = std::function<Evaluation(std::span<const double> x)>;

enum class GlobalAlgorithm {
  kIsres,           ///< GN_ISRES, constraint handled by stochastic ranking (default)
  kAuglagDirectL,   ///< AUGLAG over GN_DIRECT_L (deterministic)
  kAuglagCrs2,      ///< AUGLAG over GN_CRS2_LM
  kLatinHypercube,  ///< a seeded Latin-hypercube sample (the local starts are its best points)
  kNone,            ///< no global stage: local polishes from Variable::initial only
};

enum class LocalAlgorithm {
  kCobyla,        ///< LN_COBYLA with the constraint (default)
  kSbplxPenalty,  ///< LN_SBPLX on f + penalty_weight * max(0, g)
  /// LD_SLSQP (sequential quadratic programming) with the constraints and exact gradients from
  /// OptimizerOptions::evaluate_with_gradient; in epigraph form with objective parts.
  kSlsqp,
  /// LD_CCSAQ (conservative convex separable approximations) with the same gradients.
  kCcsaq,
  kNone,  ///< no local polish
};

struct OptimizerOptions {
  int max_evaluations = 5000;  ///< total evaluations of the callback, all stages (>= 10)
  double max_seconds = 600.0;  ///< wall-clock limit over all stages (> 0)
  std::uint64_t seed = 1;      ///< seeds every random stage
  GlobalAlgorithm global = GlobalAlgorithm::kIsres;
  LocalAlgorithm local = LocalAlgorithm::kCobyla;
  double global_fraction = 0.6;        ///< share of max_evaluations for the global stage, [0, 1]
  int local_starts = 3;                ///< planned distinct local starts, sharing the budget (>= 1)
  bool use_full_budget = true;         ///< more distinct starts while budget is left
  double start_separation = 0.1;       ///< min max-norm distance of two local starts (u space)
  double local_initial_step = 0.05;    ///< initial local step (u space), (0, 0.5]
  double xtol_abs = 1e-7;              ///< local stopping tolerance on u (> 0)
  double ftol_rel = 1e-10;             ///< local stopping tolerance on f (> 0)
  double feasibility_tolerance = 0.0;  ///< g <= this is feasible (>= 0)
  double penalty_weight = 1e3;         ///< exact-penalty weight for kSbplxPenalty (> 0)
  double failure_objective = 1e6;      ///< f passed to NLopt when an evaluation is not ok
  double failure_constraint = 1e6;     ///< g passed to NLopt when an evaluation is not ok
  double bound_tolerance = 5e-3;  ///< x_i "on a bound" when u_i within this of 0 or 1, [0, 0.5)
  int isres_population = 0;       ///< 0 = NLopt's default 20 (n + 1)
  int extra_constraints = 0;      ///< size of Evaluation::g_extra, [0, 100]
  int objective_parts = 0;        ///< size of Evaluation::f_parts (0: f alone), [0, 100]
  /// Points (physical values, Variable order) evaluated right after the initial point and
  /// polished first, before the global stage's best points: warm starts, e.g. the optima of
  /// simpler networks mapped into this one's variables. Values are clamped into the bounds.
  std::vector<std::vector<double>> start_points;
  /// The same problem as the EvaluationFunction, returning the gradients too (Evaluation::df..);
  /// required by the gradient-based local stages (kSlsqp, kCcsaq), which call it at every local
  /// point; the global stage keeps calling the plain function. Each call counts as one
  /// evaluation of the budget. Not part of the options' identity (config hashes).
  EvaluationFunction evaluate_with_gradient;

  /// Throws runtime::OptionError naming the option, its value and the allowed range.
  void validate() const;
  /// The options' identity for config hashes: every field that affects results (all but
  /// evaluate_with_gradient), in a stable order; enums as their integer values. A field added
  /// here must be added there (it does not compile otherwise) and to its test.
  nlohmann::ordered_json to_json() const;
};

enum class OptimizeStatus {
  kConverged,        ///< the last local polish met its tolerances
  kBudgetExhausted,  ///< max_evaluations used up (the normal end of a global-heavy run)
  kTimeLimit,        ///< max_seconds reached; the result is the best found so far
  kRoundoffLimited,  ///< NLopt stopped on round-off; the best point found stands
  kNoFeasiblePoint,  ///< no evaluated point satisfied g <= tolerance (x = least infeasible)
  kObjectiveFailed,  ///< the evaluation function threw (message has its text)
  kNloptFailure,     ///< NLopt failed (invalid arguments, out of memory, generic failure)
};

/// "converged", "budget_exhausted", ... (stable names for reports).
const char* to_string(OptimizeStatus status);

/// Which bound a variable sits on.
enum class BoundHit { kNone, kLower, kUpper };
const char* to_string(BoundHit hit);

/// What one NLopt run did (for reports and diagnostics).
struct StageReport {
  std::string algorithm;  ///< e.g. "GN_ISRES", "LN_COBYLA"
  std::string result;     ///< NLopt's result, e.g. "MAXEVAL_REACHED", "XTOL_REACHED"
  int evaluations = 0;
  double best_f = 0.0;  ///< best feasible f after the stage (inf when none yet)
};

struct OptimizeResult {
  OptimizeStatus status = OptimizeStatus::kNloptFailure;
  std::string message;              ///< always set: what happened, in words
  bool feasible = false;            ///< x satisfies the constraint (re-checked after NLopt)
  std::vector<double> x;            ///< physical values (best feasible, else least infeasible)
  double f = 0.0;                   ///< at x (+inf when nothing could be evaluated)
  double g = 0.0;                   ///< at x: the largest constraint value
  std::vector<double> constraints;  ///< at x: g, then the extra constraints
  std::vector<BoundHit> on_bound;   ///< per variable
  int evaluations = 0;              ///< callback calls, all stages and the re-check
  int failed_evaluations = 0;       ///< evaluations that were not ok or not finite
  std::string first_failure;        ///< message of the first such evaluation
  double seconds = 0.0;
  std::vector<StageReport> stages;

  /// A point that can be used: feasible, and no failure of the optimiser or the objective.
  bool usable() const;
};

/// Runs the staged optimisation. Throws runtime::OptionError for bad options or bounds (before
/// any evaluation); everything that goes wrong afterwards is reported in the result.
OptimizeResult optimize(const std::vector<Variable>& variables, const EvaluationFunction& evaluate,
                        const OptimizerOptions& options = {});

/// u in [0,1] of a physical value (log-normalised), and back.
double to_unit(const Variable& v, double x);
double from_unit(const Variable& v, double u);

}  // namespace hisnet::optimization
