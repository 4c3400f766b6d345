#pragma once
/// \file
/// The state one optimize() call shares between its stages (docs/DESIGN.md "The optimiser"):
/// the evaluation count against the budget and the clock, the cache of the last point, the
/// failure penalties NLopt sees, the best feasible and least infeasible points recorded inside
/// the callback, the archive the local starts come from, and the NLopt callbacks. Internal to
/// hisnet_optimization.

#include <nlopt.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/optimizer_status.h"

namespace hisnet::optimization {

/// SplitMix64: a well-mixed 64-bit value from (seed, stream); seeds the random stages
/// (stream 0: NLopt's global stages, 1: random local starts, 2: the Latin hypercube).
std::uint64_t stage_seed(std::uint64_t seed, std::uint64_t stream);

/// One evaluated point in u space.
struct Record {
  std::vector<double> u;
  double f = std::numeric_limits<double>::infinity();
  double g = std::numeric_limits<double>::infinity();  ///< largest constraint value
  std::vector<double> gs;  ///< every constraint value: g, then Evaluation::g_extra
  std::vector<double> fs;  ///< Evaluation::f_parts (objective_parts of them)
  bool ok = false;
  /// d/du (n each, row-major) of f, then of each part, then of each constraint (gs order);
  /// empty unless evaluated with the gradient.
  std::vector<double> grad;
};

/// How the NLopt-facing values are formed; a stage sets it for its runs.
struct RunMode {
  bool penalty = false;   ///< objective = f + penalty_weight * sum max(0, g_i) (LN_SBPLX)
  bool epigraph = false;  ///< NLopt's point is (u, t): objective t, constraints part_i - t <= 0
  /// Added to every constraint NLopt sees (not to the recorded values): gradient solvers
  /// converge onto an active constraint from outside, and a point 1e-15 outside is infeasible.
  double constraint_margin = 0.0;
};

/// Owns the bookkeeping shared by every stage of one optimize() call.
class OptimizationRun {
 public:
  OptimizationRun(const std::vector<Variable>& variables, const EvaluationFunction& evaluate,
                  const OptimizerOptions& options);

  const OptimizerOptions& options() const { return opt_; }
  const std::vector<Variable>& variables() const { return vars_; }
  std::size_t n() const { return vars_.size(); }
  double elapsed() const;
  int evaluations() const { return evaluations_; }
  int remaining() const;  ///< of the budget (one evaluation is kept for the re-check)
  double remaining_seconds() const { return opt_.max_seconds - elapsed(); }
  bool stopped() const { return reason_ != StopReason::kNone; }
  StopReason reason() const { return reason_; }
  const std::string& failure() const { return failure_; }

  /// The NLopt object running now (force-stopped when the run stops), or nullptr.
  void set_current(nlopt_opt o) { current_ = o; }
  /// While on, every ok evaluation is kept in archive() (the global stage's sample).
  void set_archiving(bool on) { archiving_ = on; }
  void set_mode(const RunMode& mode) { mode_ = mode; }
  const std::vector<Record>& archive() const { return archive_; }

  bool have_feasible() const { return have_feasible_; }
  const Record& best_feasible() const { return best_feasible_; }
  bool have_ok() const { return have_ok_; }
  const Record& least_infeasible() const { return least_infeasible_; }
  int failed() const { return failed_; }
  const std::string& first_failure() const { return first_failure_; }

  std::vector<double> to_x(const double* u) const;

  /// The values NLopt sees at u: cached for the objective/constraint pair at the same point;
  /// penalties once the run is stopped or out of budget or time.
  const Record& point(const double* u, bool with_gradient = false);
  /// What NLopt's objective is at u (and its gradient in u, when grad is not null).
  double objective_value(const double* u, double* grad);
  /// NLopt's m constraint values at u (and their gradients, m rows).
  void constraint_values(const double* u, unsigned m, double* out, double* grad);
  /// g and the extra constraints.
  unsigned constraint_count() const;
  /// The objective parts' constraints in epigraph mode (0 otherwise).
  unsigned epigraph_count() const;

  /// One evaluation outside NLopt (start points, the sample, the re-check); allow_reserved
  /// lets it use the evaluation kept for the re-check. Returns false when stopped.
  bool evaluate_direct(Record& r, bool allow_reserved);

 private:
  void penalise(Record& r) const;
  void stop(StopReason reason, std::string message);
  void evaluate_at(Record& r, bool with_gradient);
  bool shapes_ok(const std::vector<double>& x);
  bool store_gradient(Record& r, const std::vector<double>& x);
  void record(const Record& r);
  std::string describe(const std::vector<double>& x) const;

  const std::vector<Variable>& vars_;
  const EvaluationFunction& evaluate_;
  const OptimizerOptions& opt_;
  std::chrono::steady_clock::time_point start_;
  int budget_;
  int evaluations_ = 0;
  StopReason reason_ = StopReason::kNone;
  std::string failure_;
  nlopt_opt current_ = nullptr;
  bool archiving_ = false;
  RunMode mode_;
  std::vector<Record> archive_;
  Record last_;
  bool have_last_ = false;
  Evaluation last_raw_;  ///< the evaluation function's result at the last evaluated point
  Record best_feasible_, least_infeasible_;
  bool have_feasible_ = false, have_ok_ = false;
  int failed_ = 0;
  std::string first_failure_;
};

/// NLopt's objective and constraint callbacks; data is the OptimizationRun.
double objective_callback(unsigned n, const double* u, double* grad, void* data) noexcept;
void constraints_callback(unsigned m, double* result, unsigned n, const double* u, double* grad,
                          void* data) noexcept;

}  // namespace hisnet::optimization
