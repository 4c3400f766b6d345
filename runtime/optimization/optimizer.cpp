/// \file
/// optimize(): the stages in order (docs/DESIGN.md "The optimiser"). The run state is in
/// optimizer_run.h, the stages behind optimizer_stage.h, the local starts in optimizer_starts.h,
/// the final status in optimizer_status.h.

#include "runtime/optimization/optimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "runtime/errors.h"
#include "runtime/optimization/optimizer_run.h"
#include "runtime/optimization/optimizer_stage.h"
#include "runtime/optimization/optimizer_starts.h"
#include "runtime/optimization/optimizer_status.h"

namespace hisnet::optimization {

using runtime::OptionError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool uses_gradient(LocalAlgorithm a) {
  return a == LocalAlgorithm::kSlsqp || a == LocalAlgorithm::kCcsaq;
}

/// Throws OptionError for anything optimize() cannot start with.
void check_problem(const std::vector<Variable>& variables, const EvaluationFunction& evaluate,
                   const OptimizerOptions& options) {
  options.validate();
  if (variables.empty()) throw OptionError("optimizer: no variables to optimise");
  if (!evaluate) throw OptionError("optimizer: no evaluation function");
  if (uses_gradient(options.local) && !options.evaluate_with_gradient) {
    throw OptionError(
        "optimizer: local = " +
        std::string(options.local == LocalAlgorithm::kSlsqp ? "LD_SLSQP" : "LD_CCSAQ") +
        " needs gradients, but OptimizerOptions::evaluate_with_gradient is empty");
  }
  for (const Variable& v : variables) {
    const std::string what = "variable " + v.name;
    if (!(std::isfinite(v.lower) && v.lower > 0)) {
      throw OptionError(what + ": lower bound " + number(v.lower) + " must be finite and > 0");
    }
    if (!(std::isfinite(v.upper) && v.upper > v.lower)) {
      throw OptionError(what + ": upper bound " + number(v.upper) +
                        " must be finite and > the lower bound " + number(v.lower));
    }
    if (v.initial != 0.0 &&
        !(std::isfinite(v.initial) && v.initial >= v.lower && v.initial <= v.upper)) {
      throw OptionError(what + ": initial value " + number(v.initial) + " is outside [" +
                        number(v.lower) + ", " + number(v.upper) + "] (0 = mid-point)");
    }
  }
}

/// The stages' reports, and whether NLopt itself failed in one of them.
class StageLog {
 public:
  explicit StageLog(const OptimizationRun& run) : run_(run) {}

  void record(const StageOutcome& out, int evaluations_before) {
    StageReport s;
    s.algorithm = out.algorithm;
    s.result = result_name(out.result);
    s.evaluations = run_.evaluations() - evaluations_before;
    s.best_f = run_.have_feasible() ? run_.best_feasible().f : kInf;
    reports_.push_back(s);
    last_result_ = out.result;
    // A forced stop is ours (budget, time, exception); anything else negative is NLopt's,
    // except a gradient stage's generic failure, which ends that run only.
    const bool soft = out.failure_is_soft && out.result == NLOPT_FAILURE;
    if (is_nlopt_failure(out.result) && !run_.stopped() && !soft) {
      nlopt_failed_ = true;
      nlopt_message_ =
          out.algorithm + " returned " + s.result + (out.errmsg.empty() ? "" : ": ") + out.errmsg;
    }
  }

  /// Runs the stage from start when it is active, and records it.
  void run(const Stage& stage, OptimizationRun& run, const StageStart& start) {
    if (!stage.active()) return;
    const int before = run.evaluations();
    record(stage.run(run, start), before);
  }

  bool nlopt_failed() const { return nlopt_failed_; }
  const std::string& nlopt_message() const { return nlopt_message_; }
  nlopt_result last_result() const { return last_result_; }
  std::vector<StageReport>& reports() { return reports_; }

 private:
  const OptimizationRun& run_;
  std::vector<StageReport> reports_;
  bool nlopt_failed_ = false;
  std::string nlopt_message_;
  nlopt_result last_result_ = NLOPT_SUCCESS;
};

/// Evaluates the initial point, then the given start points (returned as u, in order).
std::vector<std::vector<double>> evaluate_starts(OptimizationRun& run, Record& initial) {
  const std::vector<Variable>& variables = run.variables();
  const std::size_t n = variables.size();
  initial.u.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    initial.u[i] = variables[i].initial == 0.0 ? 0.5 : to_unit(variables[i], variables[i].initial);
  }
  run.evaluate_direct(initial, false);
  std::vector<std::vector<double>> warm;
  for (const auto& x : run.options().start_points) {
    if (x.size() != n) {
      throw OptionError("optimizer: a start point has " + std::to_string(x.size()) +
                        " values for " + std::to_string(n) + " variables");
    }
    Record r;
    r.u.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      r.u[i] = std::isfinite(x[i]) && x[i] > 0 ? to_unit(variables[i], x[i]) : 0.5;
    }
    warm.push_back(r.u);
    if (!run.evaluate_direct(r, false)) break;
  }
  return warm;
}

/// The global stage on its share of the budget, from the initial point.
void run_global(OptimizationRun& run, const std::vector<double>& initial, StageLog& log) {
  const OptimizerOptions& options = run.options();
  const int budget =
      static_cast<int>(std::lround(options.global_fraction * (options.max_evaluations - 1))) - 1;
  const std::unique_ptr<Stage> stage = make_global_stage(options);
  if (!stage->active() || budget <= 0 || run.stopped()) return;
  nlopt_srand(static_cast<unsigned long>(stage_seed(options.seed, 0)));
  log.run(*stage, run, {initial, budget, 0.0, false});
}

/// Local runs from distinct good points, then a last polish from the best point with a tenth of
/// the step. The planned starts share the budget equally (one share kept for the refinement,
/// except with a gradient solver, whose step is not a parameter); when they converge early and
/// use_full_budget is set, further distinct starts use what is left.
void run_local(OptimizationRun& run, const std::vector<std::vector<double>>& starts,
               std::size_t warm_count, StageLog& log) {
  const OptimizerOptions& options = run.options();
  const std::unique_ptr<Stage> stage = make_local_stage(options);
  if (!stage->active() || run.stopped() || log.nlopt_failed()) return;
  const int min_run = 2 * static_cast<int>(run.n()) + 2;
  const int reserve = uses_gradient(options.local) ? 0 : 1;
  const std::size_t planned = std::min<std::size_t>(
      std::max<std::size_t>(static_cast<std::size_t>(options.local_starts), warm_count),
      starts.size());
  for (std::size_t k = 0; k < starts.size() && !run.stopped() && !log.nlopt_failed(); ++k) {
    int share;
    if (k < planned) {
      share = run.remaining() / static_cast<int>(planned - k + static_cast<std::size_t>(reserve));
    } else {
      if (!options.use_full_budget) break;
      share = run.remaining() / 2;
    }
    if (share < min_run) break;
    log.run(*stage, run, {starts[k], share, options.local_initial_step, false});
  }
  if (run.have_feasible() && !run.stopped() && !log.nlopt_failed() && run.remaining() >= min_run) {
    log.run(*stage, run,
            {run.best_feasible().u, run.remaining(), options.local_initial_step * 0.1, true});
  }
}

/// The best feasible point seen (else the least infeasible), never NLopt's last x; re-checked
/// with the evaluation kept for it. Fills x, f, g, constraints, feasible; returns the re-check's
/// note (empty when it agrees) and whether the answer could be evaluated.
std::pair<std::string, bool> answer(OptimizationRun& run, const Record& initial,
                                    OptimizeResult& res) {
  Record best;
  if (run.have_feasible()) {
    best = run.best_feasible();
  } else if (run.have_ok()) {
    best = run.least_infeasible();
  } else {
    best = initial;
    best.ok = false;
  }
  res.x = run.to_x(best.u.data());
  res.f = best.ok ? best.f : kInf;
  res.g = best.ok ? best.g : kInf;
  res.constraints = best.ok ? best.gs : std::vector<double>(run.constraint_count(), kInf);
  res.feasible = run.have_feasible();
  if (run.reason() == StopReason::kObjectiveFailed || !best.ok) return {"", best.ok};
  Record check;
  check.u = best.u;
  if (!run.evaluate_direct(check, true)) return {"", best.ok};
  if (check.ok && check.f == best.f && check.g == best.g) return {"", best.ok};
  res.f = check.ok ? check.f : kInf;
  res.g = check.ok ? check.g : kInf;
  if (check.ok) res.constraints = check.gs;
  res.feasible = check.ok && check.g <= run.options().feasibility_tolerance;
  return {"; re-evaluation at the reported point gave f = " + number(check.f) +
              ", g = " + number(check.g) + " (was " + number(best.f) + ", " + number(best.g) +
              "): the evaluation function is not deterministic",
          best.ok};
}

std::vector<BoundHit> bound_hits(const std::vector<Variable>& variables,
                                 const std::vector<double>& x, double tolerance) {
  std::vector<BoundHit> hits(variables.size(), BoundHit::kNone);
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const double u = to_unit(variables[i], x[i]);
    if (u <= tolerance) {
      hits[i] = BoundHit::kLower;
    } else if (u >= 1.0 - tolerance) {
      hits[i] = BoundHit::kUpper;
    }
  }
  return hits;
}

}  // namespace

const char* to_string(OptimizeStatus status) {
  switch (status) {
    case OptimizeStatus::kConverged:
      return "converged";
    case OptimizeStatus::kBudgetExhausted:
      return "budget_exhausted";
    case OptimizeStatus::kTimeLimit:
      return "time_limit";
    case OptimizeStatus::kRoundoffLimited:
      return "roundoff_limited";
    case OptimizeStatus::kNoFeasiblePoint:
      return "no_feasible_point";
    case OptimizeStatus::kObjectiveFailed:
      return "objective_failed";
    case OptimizeStatus::kNloptFailure:
      return "nlopt_failure";
  }
  return "unknown";
}

const char* to_string(BoundHit hit) {
  switch (hit) {
    case BoundHit::kNone:
      return "none";
    case BoundHit::kLower:
      return "lower";
    case BoundHit::kUpper:
      return "upper";
  }
  return "unknown";
}

bool OptimizeResult::usable() const {
  return feasible &&
         (status == OptimizeStatus::kConverged || status == OptimizeStatus::kBudgetExhausted ||
          status == OptimizeStatus::kTimeLimit || status == OptimizeStatus::kRoundoffLimited);
}

double to_unit(const Variable& v, double x) {
  return std::clamp(std::log(x / v.lower) / std::log(v.upper / v.lower), 0.0, 1.0);
}

double from_unit(const Variable& v, double u) {
  const double x = v.lower * std::exp(std::clamp(u, 0.0, 1.0) * std::log(v.upper / v.lower));
  return std::clamp(x, v.lower, v.upper);
}

OptimizeResult optimize(const std::vector<Variable>& variables, const EvaluationFunction& evaluate,
                        const OptimizerOptions& options) {
  check_problem(variables, evaluate, options);
  OptimizationRun run(variables, evaluate, options);
  StageLog log(run);
  Record initial;
  run.set_archiving(true);
  const std::vector<std::vector<double>> warm = evaluate_starts(run, initial);
  run_global(run, initial.u, log);
  run.set_archiving(false);
  if (options.local != LocalAlgorithm::kNone && !run.stopped() && !log.nlopt_failed()) {
    run_local(run, choose_starts(run.archive(), warm, initial.u, options), warm.size(), log);
  }

  OptimizeResult res;
  const auto [recheck_note, evaluated] = answer(run, initial, res);
  res.on_bound = bound_hits(variables, res.x, options.bound_tolerance);
  res.evaluations = run.evaluations();
  res.failed_evaluations = run.failed();
  res.first_failure = run.first_failure();
  res.seconds = run.elapsed();
  res.stages = std::move(log.reports());

  StatusInputs in;
  in.stop = run.reason();
  in.stop_message = run.failure();
  in.nlopt_failed = log.nlopt_failed();
  in.nlopt_message = log.nlopt_message();
  in.last_result = log.last_result();
  in.feasible = res.feasible;
  in.evaluated = evaluated;
  in.g = res.g;
  in.first_failure = res.first_failure;
  in.evaluations = res.evaluations;
  in.max_seconds = options.max_seconds;
  FinalStatus status = final_status(in);
  res.status = status.status;
  res.message = std::move(status.message) + recheck_note;
  return res;
}

}  // namespace hisnet::optimization
