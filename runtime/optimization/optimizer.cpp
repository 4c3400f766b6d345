#include "runtime/optimization/optimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <utility>

#include "runtime/errors.h"

namespace hisnet::optimization {

using runtime::OptionError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxStarts = 1000;  // local start points considered at most

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// SplitMix64: a well-mixed 64-bit value from (seed, stream); used for stage seeds.
std::uint64_t mix(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void require(bool ok, const std::string& name, double value, const std::string& range) {
  if (!ok) {
    throw OptionError("optimizer option " + name + " = " + number(value) + " is out of range (" +
                      range + ")");
  }
}

/// One evaluated point in u space.
struct Record {
  std::vector<double> u;
  double f = kInf;
  double g = kInf;         ///< largest constraint value (the violation when > tolerance)
  std::vector<double> gs;  ///< every constraint value: g, then Evaluation::g_extra
  std::vector<double> fs;  ///< Evaluation::f_parts (objective_parts of them)
  bool ok = false;
  /// d/du (n each, row-major) of f, then of each part, then of each constraint (gs order);
  /// empty unless evaluated with the gradient.
  std::vector<double> grad;
};

enum class StopReason { kNone, kBudget, kTime, kObjectiveFailed };

/// Owns the bookkeeping shared by every stage: evaluation cache, budget, clock, best points.
class Run {
 public:
  Run(const std::vector<Variable>& variables, const EvaluationFunction& evaluate,
      const OptimizerOptions& options)
      : vars_(variables),
        evaluate_(evaluate),
        opt_(options),
        start_(std::chrono::steady_clock::now()),
        budget_(options.max_evaluations - 1) {}  // one evaluation is kept for the re-check

  std::size_t n() const { return vars_.size(); }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  int evaluations() const { return evaluations_; }
  int remaining() const { return std::max(0, budget_ - evaluations_); }
  double remaining_seconds() const { return opt_.max_seconds - elapsed(); }
  bool stopped() const { return reason_ != StopReason::kNone; }
  StopReason reason() const { return reason_; }
  const std::string& failure() const { return failure_; }

  void set_current(nlopt_opt o) { current_ = o; }
  void set_archiving(bool on) { archiving_ = on; }
  void set_penalty_mode(bool on) { penalty_mode_ = on; }
  /// Added to every constraint NLopt sees (not to the recorded values): gradient solvers
  /// converge onto an active constraint from outside, and a point 1e-15 outside is infeasible.
  void set_constraint_margin(double margin) { constraint_margin_ = margin; }
  const std::vector<Record>& archive() const { return archive_; }

  bool have_feasible() const { return have_feasible_; }
  const Record& best_feasible() const { return best_feasible_; }
  bool have_ok() const { return have_ok_; }
  const Record& least_infeasible() const { return least_infeasible_; }
  int failed() const { return failed_; }
  const std::string& first_failure() const { return first_failure_; }

  std::vector<double> to_x(const double* u) const {
    std::vector<double> x(n());
    for (std::size_t i = 0; i < n(); ++i) x[i] = from_unit(vars_[i], u[i]);
    return x;
  }

  /// The (f, g) NLopt sees at u: cached for the objective/constraint pair at the same point.
  const Record& point(const double* u, bool with_gradient = false) {
    if (have_last_ && std::equal(u, u + n(), last_.u.begin()) &&
        (!with_gradient || !last_.grad.empty() || !last_.ok)) {
      return last_;
    }
    last_.u.assign(u, u + n());
    have_last_ = true;
    if (stopped()) {
      penalise(last_);
      return last_;
    }
    if (evaluations_ >= budget_) {
      stop(StopReason::kBudget, "");
      penalise(last_);
      return last_;
    }
    if (elapsed() >= opt_.max_seconds) {
      stop(StopReason::kTime, "");
      penalise(last_);
      return last_;
    }
    evaluate_at(last_, with_gradient);
    return last_;
  }

  /// Epigraph mode (local COBYLA with objective parts): NLopt's point is (u, t), the objective
  /// is t and the parts become constraints part_i - t <= 0.
  void set_epigraph(bool on) { epigraph_ = on; }
  unsigned epigraph_count() const {
    return epigraph_ ? static_cast<unsigned>(opt_.objective_parts) : 0u;
  }

  double objective_value(const double* u, double* grad) {
    const std::size_t nn = n();
    if (epigraph_) {
      point(u, grad != nullptr);  // evaluated (and cached) so the constraint call at u is free
      if (grad) {
        std::fill(grad, grad + nn + 1, 0.0);
        grad[nn] = 1.0;  // d t / d (u, t)
      }
      return u[nn];
    }
    const Record& r = point(u, grad != nullptr);
    if (grad) {
      if (r.ok && !r.grad.empty()) {
        std::copy(r.grad.begin(), r.grad.begin() + static_cast<std::ptrdiff_t>(nn), grad);
      } else {
        std::fill(grad, grad + nn, 0.0);
      }
    }
    if (!r.ok) {
      return penalty_mode_ ? opt_.failure_objective + opt_.penalty_weight * opt_.failure_constraint
                           : opt_.failure_objective;
    }
    if (!penalty_mode_) return r.f;
    double violation = 0.0;  // exact (L1) penalty
    for (double g : r.gs) violation += std::max(0.0, g);
    return r.f + opt_.penalty_weight * violation;
  }
  void constraint_values(const double* u, unsigned m, double* out, double* grad) {
    const Record& r = point(u, grad != nullptr);
    const unsigned c = constraint_count();
    const std::size_t nn = n(), width = epigraph_ ? nn + 1 : nn;
    const std::size_t parts = r.fs.size();
    for (unsigned i = 0; i < m; ++i) {
      if (!r.ok) {
        out[i] = opt_.failure_constraint;
      } else {
        out[i] = i < c ? r.gs[i] + constraint_margin_ : r.fs[i - c] - u[nn];
      }
      if (!grad) continue;
      double* row = grad + i * width;
      std::fill(row, row + width, 0.0);
      if (!r.ok || r.grad.empty()) continue;
      // Rows of Record::grad: f, the parts, then the constraints.
      const std::size_t source = i < c ? 1 + parts + i : 1 + (i - c);
      std::copy(r.grad.begin() + static_cast<std::ptrdiff_t>(source * nn),
                r.grad.begin() + static_cast<std::ptrdiff_t>((source + 1) * nn), row);
      if (i >= c) row[nn] = -1.0;  // part_i - t
    }
  }
  unsigned constraint_count() const { return 1u + static_cast<unsigned>(opt_.extra_constraints); }

  /// One evaluation outside NLopt (initial point, re-check). Returns false when stopped.
  bool evaluate_direct(Record& r, bool allow_reserved) {
    if (reason_ == StopReason::kObjectiveFailed) return false;
    if (!allow_reserved && evaluations_ >= budget_) return false;
    if (!allow_reserved && elapsed() >= opt_.max_seconds) {
      stop(StopReason::kTime, "");
      return false;
    }
    evaluate_at(r, false);
    have_last_ = false;
    return reason_ != StopReason::kObjectiveFailed;
  }

  /// The objective's raw result at r.u (used by the re-check), set by evaluate_at.
  Evaluation last_raw;

 private:
  void penalise(Record& r) const {
    r.f = opt_.failure_objective;
    r.g = opt_.failure_constraint;
    r.gs.assign(constraint_count(), opt_.failure_constraint);
    r.ok = false;
  }

  void stop(StopReason reason, std::string message) {
    if (reason_ == StopReason::kNone) {
      reason_ = reason;
      failure_ = std::move(message);
    }
    if (current_) nlopt_force_stop(current_);
  }

  void evaluate_at(Record& r, bool with_gradient) {
    ++evaluations_;
    const std::vector<double> x = to_x(r.u.data());
    r.grad.clear();
    try {
      last_raw = with_gradient ? opt_.evaluate_with_gradient(std::span<const double>(x))
                               : evaluate_(std::span<const double>(x));
    } catch (const std::exception& e) {
      stop(StopReason::kObjectiveFailed, describe(x) + " threw: " + e.what());
      penalise(r);
      return;
    } catch (...) {
      stop(StopReason::kObjectiveFailed, describe(x) + " threw an unknown exception");
      penalise(r);
      return;
    }
    if (last_raw.ok &&
        last_raw.g_extra.size() != static_cast<std::size_t>(opt_.extra_constraints)) {
      stop(StopReason::kObjectiveFailed,
           describe(x) + " returned " + std::to_string(last_raw.g_extra.size()) +
               " extra constraint values; the optimiser expects " +
               std::to_string(opt_.extra_constraints) + " (OptimizerOptions::extra_constraints)");
      penalise(r);
      return;
    }
    if (last_raw.ok && opt_.objective_parts > 0) {
      if (last_raw.f_parts.size() != static_cast<std::size_t>(opt_.objective_parts)) {
        stop(StopReason::kObjectiveFailed,
             describe(x) + " returned " + std::to_string(last_raw.f_parts.size()) +
                 " objective parts; the optimiser expects " + std::to_string(opt_.objective_parts) +
                 " (OptimizerOptions::objective_parts)");
        penalise(r);
        return;
      }
      last_raw.f = *std::max_element(last_raw.f_parts.begin(), last_raw.f_parts.end());
    }
    bool finite = std::isfinite(last_raw.f) && std::isfinite(last_raw.g);
    for (double g : last_raw.g_extra) finite = finite && std::isfinite(g);
    for (double f : last_raw.f_parts) finite = finite && std::isfinite(f);
    r.ok = last_raw.ok && finite;
    if (!r.ok) {
      ++failed_;
      if (first_failure_.empty()) {
        first_failure_ =
            describe(x) + ": " +
            (!last_raw.ok ? (last_raw.message.empty() ? std::string("not ok") : last_raw.message)
                          : "non-finite f = " + number(last_raw.f) + ", g = " + number(last_raw.g));
      }
      penalise(r);
      return;
    }
    r.f = last_raw.f;
    r.fs = last_raw.f_parts;
    r.gs.assign(1, last_raw.g);
    r.gs.insert(r.gs.end(), last_raw.g_extra.begin(), last_raw.g_extra.end());
    r.g = *std::max_element(r.gs.begin(), r.gs.end());
    if (with_gradient && !store_gradient(r, x)) return;
    if (archiving_) archive_.push_back(r);
    if (r.g <= opt_.feasibility_tolerance) {
      if (!have_feasible_ || r.f < best_feasible_.f) {
        best_feasible_ = r;
        have_feasible_ = true;
      }
    } else if (!have_ok_ || r.g < least_infeasible_.g) {
      least_infeasible_ = r;
      have_ok_ = true;
    }
  }

  // Record::grad from last_raw's physical-x gradients: d/du_i = d/dx_i x_i ln(hi_i / lo_i)
  // (u is log-normalised). A missing or non-finite gradient stops the run with its reason.
  bool store_gradient(Record& r, const std::vector<double>& x) {
    const std::size_t nn = n(), parts = r.fs.size(), cons = r.gs.size();
    std::vector<const std::vector<double>*> rows;
    rows.push_back(&last_raw.df);
    for (const auto& d : last_raw.df_parts) rows.push_back(&d);
    rows.push_back(&last_raw.dg);
    for (const auto& d : last_raw.dg_extra) rows.push_back(&d);
    const bool need_df = parts == 0;
    bool shapes = last_raw.df_parts.size() == parts && last_raw.dg_extra.size() + 1 == cons;
    for (std::size_t k = 0; k < rows.size() && shapes; ++k) {
      shapes = rows[k]->size() == nn || (k == 0 && !need_df && rows[k]->empty());
    }
    if (!shapes) {
      stop(StopReason::kObjectiveFailed,
           describe(x) + " returned gradients of the wrong shape for " + std::to_string(nn) +
               " variables, " + std::to_string(parts) + " objective parts and " +
               std::to_string(cons) + " constraints (OptimizerOptions::evaluate_with_gradient)");
      penalise(r);
      return false;
    }
    r.grad.assign((1 + parts + cons) * nn, 0.0);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      for (std::size_t i = 0; i < rows[k]->size(); ++i) {
        const double scale = x[i] * std::log(vars_[i].upper / vars_[i].lower);
        const double d = (*rows[k])[i] * scale;
        if (!std::isfinite(d)) {
          stop(StopReason::kObjectiveFailed, describe(x) + " returned a non-finite gradient");
          penalise(r);
          return false;
        }
        r.grad[k * nn + i] = d;
      }
    }
    return true;
  }

  std::string describe(const std::vector<double>& x) const {
    std::string s = "evaluation at (";
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (i) s += ", ";
      s += vars_[i].name + " = " + number(x[i]);
    }
    return s + ")";
  }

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
  bool penalty_mode_ = false;
  bool epigraph_ = false;
  double constraint_margin_ = 0.0;
  std::vector<Record> archive_;
  Record last_;
  bool have_last_ = false;
  Record best_feasible_, least_infeasible_;
  bool have_feasible_ = false, have_ok_ = false;
  int failed_ = 0;
  std::string first_failure_;
};

double objective_cb(unsigned, const double* u, double* grad, void* data) noexcept {
  return static_cast<Run*>(data)->objective_value(u, grad);
}
void constraints_cb(unsigned m, double* result, unsigned, const double* u, double* grad,
                    void* data) noexcept {
  static_cast<Run*>(data)->constraint_values(u, m, result, grad);
}

void add_constraints(nlopt_opt o, Run& run, const OptimizerOptions& options) {
  const unsigned m = run.constraint_count() + run.epigraph_count();
  const std::vector<double> tol(m, options.feasibility_tolerance);
  nlopt_add_inequality_mconstraint(o, m, constraints_cb, &run, tol.data());
}

using OptHandle = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

OptHandle make_opt(nlopt_algorithm a, unsigned n) {
  OptHandle o(nlopt_create(a, n), &nlopt_destroy);
  if (!o) throw std::bad_alloc();
  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  nlopt_set_lower_bounds(o.get(), lo.data());
  nlopt_set_upper_bounds(o.get(), hi.data());
  return o;
}

std::string result_name(nlopt_result r) {
  const char* s = nlopt_result_to_string(r);
  return s ? s : "NLOPT_RESULT_" + std::to_string(static_cast<int>(r));
}

bool is_nlopt_failure(nlopt_result r) {
  return r == NLOPT_FAILURE || r == NLOPT_INVALID_ARGS || r == NLOPT_OUT_OF_MEMORY;
}

/// Runs one NLopt stage from u (updated in place by NLopt; ignored afterwards).
struct StageOutcome {
  nlopt_result result = NLOPT_FAILURE;
  std::string errmsg;
};

StageOutcome run_stage(Run& run, nlopt_opt o, std::vector<double> u, int max_eval) {
  StageOutcome out;
  nlopt_set_maxeval(o, std::max(1, max_eval));
  nlopt_set_maxtime(o, std::max(1e-3, run.remaining_seconds()));
  run.set_current(o);
  double f = 0.0;
  for (double& v : u) v = std::clamp(v, 0.0, 1.0);
  out.result = nlopt_optimize(o, u.data(), &f);
  run.set_current(nullptr);
  if (is_nlopt_failure(out.result)) {
    const char* m = nlopt_get_errmsg(o);
    out.errmsg = m ? m : "";
  }
  return out;
}

/// Greedy choice of distinct local start points from the archive: feasible points by f, then
/// infeasible ones by g.
std::vector<std::vector<double>> choose_starts(const Run& run, const OptimizerOptions& opt,
                                               std::size_t max_starts) {
  std::vector<const Record*> order;
  order.reserve(run.archive().size());
  for (const Record& r : run.archive()) order.push_back(&r);
  const double tol = opt.feasibility_tolerance;
  std::stable_sort(order.begin(), order.end(), [tol](const Record* a, const Record* b) {
    const bool fa = a->g <= tol, fb = b->g <= tol;
    if (fa != fb) return fa;
    return fa ? a->f < b->f : a->g < b->g;
  });
  std::vector<std::vector<double>> starts;
  for (const Record* r : order) {
    if (starts.size() >= max_starts) break;
    bool distinct = true;
    for (const auto& s : starts) {
      double d = 0.0;
      for (std::size_t i = 0; i < s.size(); ++i) d = std::max(d, std::abs(s[i] - r->u[i]));
      if (d < opt.start_separation) {
        distinct = false;
        break;
      }
    }
    if (distinct) starts.push_back(r->u);
  }
  return starts;
}

/// One local COBYLA run on the epigraph form: variables (u, t), minimise t subject to the
/// constraints and part_i(u) - t <= 0; t starts at the objective of u0 (docs/DESIGN.md).
template <class Record_stage>
void epigraph_run(Run& run, const OptimizerOptions& options, nlopt_algorithm algorithm,
                  const std::vector<double>& u0, int share, double step,
                  const Record_stage& record) {
  const unsigned n = static_cast<unsigned>(run.n());
  const int before = run.evaluations();
  std::vector<double> start = u0;
  for (double& v : start) v = std::clamp(v, 0.0, 1.0);
  const Record& r0 = run.point(start.data());
  const double t0 = r0.ok ? r0.f : options.failure_objective;
  const double scale = std::max(1.0, std::abs(t0));
  OptHandle o(nlopt_create(algorithm, n + 1), &nlopt_destroy);
  if (!o) throw std::bad_alloc();
  std::vector<double> lo(n + 1, 0.0), hi(n + 1, 1.0), dx(n + 1, step),
      xtol(n + 1, options.xtol_abs);
  lo[n] = t0 - 10.0 * scale;
  hi[n] = t0 + 10.0 * scale;
  dx[n] = 1e-2 * scale;
  xtol[n] = 1e-9 * scale;
  nlopt_set_lower_bounds(o.get(), lo.data());
  nlopt_set_upper_bounds(o.get(), hi.data());
  nlopt_set_min_objective(o.get(), objective_cb, &run);
  run.set_epigraph(true);
  add_constraints(o.get(), run, options);
  nlopt_set_xtol_abs(o.get(), xtol.data());
  nlopt_set_ftol_rel(o.get(), options.ftol_rel);
  nlopt_set_initial_step(o.get(), dx.data());
  start.push_back(t0);
  // run_stage clamps every coordinate into [0, 1]; t is not, so call NLopt directly.
  StageOutcome out;
  nlopt_set_maxeval(o.get(), std::max(1, share - (run.evaluations() - before)));
  nlopt_set_maxtime(o.get(), std::max(1e-3, run.remaining_seconds()));
  run.set_current(o.get());
  double f = 0.0;
  out.result = nlopt_optimize(o.get(), start.data(), &f);
  run.set_current(nullptr);
  run.set_epigraph(false);
  if (is_nlopt_failure(out.result)) {
    const char* m = nlopt_get_errmsg(o.get());
    out.errmsg = m ? m : "";
  }
  record(out, before);
}

constexpr double kGradientConstraintMargin = 1e-9;

nlopt_algorithm local_algorithm(LocalAlgorithm a) {
  switch (a) {
    case LocalAlgorithm::kSbplxPenalty:
      return NLOPT_LN_SBPLX;
    case LocalAlgorithm::kSlsqp:
      return NLOPT_LD_SLSQP;
    case LocalAlgorithm::kCcsaq:
      return NLOPT_LD_CCSAQ;
    case LocalAlgorithm::kCobyla:
    case LocalAlgorithm::kNone:
      break;
  }
  return NLOPT_LN_COBYLA;
}

std::string local_algorithm_name(nlopt_algorithm a) {
  switch (a) {
    case NLOPT_LD_SLSQP:
      return "LD_SLSQP";
    case NLOPT_LD_CCSAQ:
      return "LD_CCSAQ";
    case NLOPT_LN_SBPLX:
      return "LN_SBPLX";
    default:
      return "LN_COBYLA";
  }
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

void OptimizerOptions::validate() const {
  require(max_evaluations >= 10, "max_evaluations", max_evaluations, ">= 10");
  require(std::isfinite(max_seconds) && max_seconds > 0, "max_seconds", max_seconds, "finite, > 0");
  require(std::isfinite(global_fraction) && global_fraction >= 0 && global_fraction <= 1,
          "global_fraction", global_fraction, "[0, 1]");
  require(local_starts >= 1 && local_starts <= 1000, "local_starts", local_starts, "[1, 1000]");
  require(std::isfinite(start_separation) && start_separation >= 0 && start_separation <= 1,
          "start_separation", start_separation, "[0, 1]");
  require(std::isfinite(local_initial_step) && local_initial_step > 0 && local_initial_step <= 0.5,
          "local_initial_step", local_initial_step, "(0, 0.5]");
  require(std::isfinite(xtol_abs) && xtol_abs > 0, "xtol_abs", xtol_abs, "finite, > 0");
  require(std::isfinite(ftol_rel) && ftol_rel > 0, "ftol_rel", ftol_rel, "finite, > 0");
  require(std::isfinite(feasibility_tolerance) && feasibility_tolerance >= 0,
          "feasibility_tolerance", feasibility_tolerance, "finite, >= 0");
  require(std::isfinite(penalty_weight) && penalty_weight > 0, "penalty_weight", penalty_weight,
          "finite, > 0");
  require(std::isfinite(failure_objective), "failure_objective", failure_objective, "finite");
  require(std::isfinite(failure_constraint) && failure_constraint > feasibility_tolerance,
          "failure_constraint", failure_constraint, "finite, > feasibility_tolerance");
  require(std::isfinite(bound_tolerance) && bound_tolerance >= 0 && bound_tolerance < 0.5,
          "bound_tolerance", bound_tolerance, "[0, 0.5)");
  require(extra_constraints >= 0 && extra_constraints <= 100, "extra_constraints",
          extra_constraints, "[0, 100]");
  require(objective_parts >= 0 && objective_parts <= 100, "objective_parts", objective_parts,
          "[0, 100]");
  require(isres_population >= 0 && isres_population <= 100000, "isres_population", isres_population,
          "0 (NLopt default) or [1, 100000]");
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
  options.validate();
  if (variables.empty()) throw OptionError("optimizer: no variables to optimise");
  if (!evaluate) throw OptionError("optimizer: no evaluation function");
  if ((options.local == LocalAlgorithm::kSlsqp || options.local == LocalAlgorithm::kCcsaq) &&
      !options.evaluate_with_gradient) {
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

  const unsigned n = static_cast<unsigned>(variables.size());
  Run run(variables, evaluate, options);
  OptimizeResult res;
  bool nlopt_failed = false;
  std::string nlopt_message;
  nlopt_result last_result = NLOPT_SUCCESS;

  auto record_stage = [&](const std::string& name, const StageOutcome& out, int evals_before) {
    StageReport s;
    s.algorithm = name;
    s.result = result_name(out.result);
    s.evaluations = run.evaluations() - evals_before;
    s.best_f = run.have_feasible() ? run.best_feasible().f : kInf;
    res.stages.push_back(s);
    last_result = out.result;
    // A forced stop is ours (budget, time, exception); anything else negative is NLopt's.
    // SLSQP and CCSAQ end some runs with the generic NLOPT_FAILURE (e.g. SLSQP's "positive
    // directional derivative in the line search" near a kink of the peak cost): that ends the
    // run, not the optimisation; their best points were recorded.
    const bool gradient_stage = name.rfind("LD_", 0) == 0;
    const bool soft = gradient_stage && out.result == NLOPT_FAILURE;
    if (is_nlopt_failure(out.result) && !run.stopped() && !soft) {
      nlopt_failed = true;
      nlopt_message =
          name + " returned " + s.result + (out.errmsg.empty() ? "" : ": ") + out.errmsg;
    }
  };

  // Initial point (also the first start of a local-only run).
  Record initial;
  initial.u.resize(n);
  for (unsigned i = 0; i < n; ++i) {
    initial.u[i] = variables[i].initial == 0.0 ? 0.5 : to_unit(variables[i], variables[i].initial);
  }
  run.set_archiving(true);
  run.evaluate_direct(initial, false);
  std::vector<std::vector<double>> warm;  // u of the given start points, in order
  for (const auto& x : options.start_points) {
    if (x.size() != n) {
      throw OptionError("optimizer: a start point has " + std::to_string(x.size()) +
                        " values for " + std::to_string(n) + " variables");
    }
    Record r;
    r.u.resize(n);
    for (unsigned i = 0; i < n; ++i) {
      r.u[i] = std::isfinite(x[i]) && x[i] > 0 ? to_unit(variables[i], x[i]) : 0.5;
    }
    warm.push_back(r.u);
    if (!run.evaluate_direct(r, false)) break;
  }

  // Global stage.
  const int global_budget =
      static_cast<int>(std::lround(options.global_fraction * (options.max_evaluations - 1))) - 1;
  if (options.global != GlobalAlgorithm::kNone && global_budget > 0 && !run.stopped()) {
    nlopt_srand(static_cast<unsigned long>(mix(options.seed, 0)));
    const int before = run.evaluations();
    if (options.global == GlobalAlgorithm::kLatinHypercube) {
      // A seeded Latin-hypercube sample of the unit box: the archive the local starts come from.
      std::mt19937_64 rng(mix(options.seed, 2));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const int m = global_budget;
      std::vector<std::vector<int>> perm(n, std::vector<int>(static_cast<std::size_t>(m)));
      for (auto& p : perm) {
        for (int k = 0; k < m; ++k) p[static_cast<std::size_t>(k)] = k;
        for (int k = m - 1; k > 0; --k) {
          std::uniform_int_distribution<int> pick(0, k);
          std::swap(p[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(pick(rng))]);
        }
      }
      Record r;
      r.u.resize(n);
      for (int k = 0; k < m && !run.stopped(); ++k) {
        for (unsigned i = 0; i < n; ++i) {
          r.u[i] = (perm[i][static_cast<std::size_t>(k)] + unit(rng)) / m;
        }
        if (!run.evaluate_direct(r, false)) break;
      }
      StageOutcome out;
      out.result = run.stopped() ? NLOPT_FORCED_STOP : NLOPT_MAXEVAL_REACHED;
      record_stage("LATIN_HYPERCUBE", out, before);
    } else if (options.global == GlobalAlgorithm::kIsres) {
      OptHandle o = make_opt(NLOPT_GN_ISRES, n);
      nlopt_set_min_objective(o.get(), objective_cb, &run);
      add_constraints(o.get(), run, options);
      if (options.isres_population > 0) nlopt_set_population(o.get(), options.isres_population);
      nlopt_set_ftol_rel(o.get(), 1e-15);
      nlopt_set_xtol_abs1(o.get(), 1e-12);
      record_stage("GN_ISRES", run_stage(run, o.get(), initial.u, global_budget), before);
    } else {
      const bool direct = options.global == GlobalAlgorithm::kAuglagDirectL;
      OptHandle sub = make_opt(direct ? NLOPT_GN_DIRECT_L : NLOPT_GN_CRS2_LM, n);
      nlopt_set_maxeval(sub.get(), std::max(10, global_budget / 4));
      nlopt_set_ftol_rel(sub.get(), 1e-12);
      nlopt_set_xtol_abs1(sub.get(), 1e-9);
      OptHandle o = make_opt(NLOPT_AUGLAG, n);
      nlopt_set_min_objective(o.get(), objective_cb, &run);
      add_constraints(o.get(), run, options);
      nlopt_set_local_optimizer(o.get(), sub.get());
      nlopt_set_ftol_rel(o.get(), 1e-12);
      nlopt_set_xtol_abs1(o.get(), 1e-9);
      record_stage(direct ? "AUGLAG(GN_DIRECT_L)" : "AUGLAG(GN_CRS2_LM)",
                   run_stage(run, o.get(), initial.u, global_budget), before);
    }
  }
  run.set_archiving(false);

  // Local polish from distinct good points.
  if (options.local != LocalAlgorithm::kNone && !run.stopped() && !nlopt_failed) {
    std::vector<std::vector<double>> starts = choose_starts(run, options, kMaxStarts);
    if (!warm.empty()) {  // warm starts first, then the archive's points not too near them
      std::vector<std::vector<double>> merged = warm;
      for (auto& s : starts) {
        bool distinct = true;
        for (const auto& w : warm) {
          double d = 0.0;
          for (std::size_t i = 0; i < s.size(); ++i) d = std::max(d, std::abs(s[i] - w[i]));
          distinct = distinct && d >= options.start_separation;
        }
        if (distinct) merged.push_back(std::move(s));
      }
      starts = std::move(merged);
    }
    if (options.global == GlobalAlgorithm::kNone) {
      std::mt19937_64 rng(mix(options.seed, 1));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      if (warm.empty()) starts.assign(1, initial.u);
      while (starts.size() < kMaxStarts) {
        std::vector<double> u(n);
        for (double& v : u) v = unit(rng);
        starts.push_back(std::move(u));
      }
    }
    const bool penalty = options.local == LocalAlgorithm::kSbplxPenalty;
    const nlopt_algorithm algorithm = local_algorithm(options.local);
    const std::string name = penalty ? "LN_SBPLX(penalty)" : local_algorithm_name(algorithm);
    run.set_penalty_mode(penalty);
    const int min_run = 2 * static_cast<int>(n) + 2;
    const bool epigraph = !penalty && options.objective_parts > 0;
    const bool gradient = algorithm == NLOPT_LD_SLSQP || algorithm == NLOPT_LD_CCSAQ;
    // The constraints are O(1) (the caller scales them): SLSQP's last iterates sit ~1e-12
    // outside an active constraint; 1e-9 inside costs ~1e-9 of f.
    run.set_constraint_margin(gradient ? kGradientConstraintMargin : 0.0);
    auto local_run = [&](const std::vector<double>& u0, int share, bool refine) {
      const double step = options.local_initial_step * (refine ? 0.1 : 1.0);
      if (epigraph) {
        epigraph_run(
            run, options, algorithm, u0, share, step, [&](const StageOutcome& out, int before) {
              record_stage(refine ? name + "(epigraph) refine" : name + "(epigraph)", out, before);
            });
        return;
      }
      OptHandle o = make_opt(algorithm, n);
      nlopt_set_min_objective(o.get(), objective_cb, &run);
      if (!penalty) {
        add_constraints(o.get(), run, options);
      }
      nlopt_set_xtol_abs1(o.get(), options.xtol_abs);
      nlopt_set_ftol_rel(o.get(), options.ftol_rel);
      nlopt_set_initial_step1(o.get(), step);
      const int before = run.evaluations();
      record_stage(refine ? name + " refine" : name, run_stage(run, o.get(), u0, share), before);
    };
    // The planned starts share the budget equally (one share kept for the refinement); when
    // they converge early and use_full_budget is set, further distinct starts use what is left.
    const std::size_t planned = std::min<std::size_t>(
        std::max<std::size_t>(options.local_starts, warm.size()), starts.size());
    for (std::size_t k = 0; k < starts.size() && !run.stopped() && !nlopt_failed; ++k) {
      int share;
      if (k < planned) {
        // A gradient solver needs no refinement share (its step is not a parameter).
        share = run.remaining() / static_cast<int>(planned - k + (gradient ? 0 : 1));
      } else {
        if (!options.use_full_budget) break;
        share = run.remaining() / 2;
      }
      if (share < min_run) break;
      local_run(starts[k], share, false);
    }
    // A last polish from the best point with a smaller step.
    if (run.have_feasible() && !run.stopped() && !nlopt_failed && run.remaining() >= min_run) {
      local_run(run.best_feasible().u, run.remaining(), true);
    }
    run.set_penalty_mode(false);
    run.set_constraint_margin(0.0);
  }

  // The answer: the best feasible point seen, never NLopt's last x; re-checked.
  Record answer;
  if (run.have_feasible()) {
    answer = run.best_feasible();
  } else if (run.have_ok()) {
    answer = run.least_infeasible();
  } else {
    answer = initial;
    answer.ok = false;
  }
  res.x = run.to_x(answer.u.data());
  res.f = answer.ok ? answer.f : kInf;
  res.g = answer.ok ? answer.g : kInf;
  res.constraints = answer.ok ? answer.gs : std::vector<double>(run.constraint_count(), kInf);
  res.feasible = run.have_feasible();
  std::string recheck_note;
  if (run.reason() != StopReason::kObjectiveFailed && answer.ok) {
    Record check;
    check.u = answer.u;
    if (run.evaluate_direct(check, true)) {
      const bool same = check.ok && check.f == answer.f && check.g == answer.g;
      if (!same) {
        recheck_note = "; re-evaluation at the reported point gave f = " + number(check.f) +
                       ", g = " + number(check.g) + " (was " + number(answer.f) + ", " +
                       number(answer.g) + "): the evaluation function is not deterministic";
        res.f = check.ok ? check.f : kInf;
        res.g = check.ok ? check.g : kInf;
        if (check.ok) res.constraints = check.gs;
        res.feasible = check.ok && check.g <= options.feasibility_tolerance;
      }
    }
  }

  res.on_bound.resize(n, BoundHit::kNone);
  for (unsigned i = 0; i < n; ++i) {
    const double u = to_unit(variables[i], res.x[i]);
    if (u <= options.bound_tolerance) {
      res.on_bound[i] = BoundHit::kLower;
    } else if (u >= 1.0 - options.bound_tolerance) {
      res.on_bound[i] = BoundHit::kUpper;
    }
  }
  res.evaluations = run.evaluations();
  res.failed_evaluations = run.failed();
  res.first_failure = run.first_failure();
  res.seconds = run.elapsed();

  const std::string counts = " after " + std::to_string(res.evaluations) + " evaluations";
  if (run.reason() == StopReason::kObjectiveFailed) {
    res.status = OptimizeStatus::kObjectiveFailed;
    res.message = "stopped: the " + run.failure() + counts;
  } else if (nlopt_failed) {
    res.status = OptimizeStatus::kNloptFailure;
    res.message = "NLopt failed: " + nlopt_message + counts;
  } else if (!res.feasible) {
    res.status = OptimizeStatus::kNoFeasiblePoint;
    res.message =
        "no feasible point found" + counts +
        (answer.ok ? "; least infeasible g = " + number(res.g) : "; no point could be evaluated") +
        (res.first_failure.empty() ? "" : "; first failure: " + res.first_failure);
  } else if (run.reason() == StopReason::kTime) {
    res.status = OptimizeStatus::kTimeLimit;
    res.message = "time limit of " + number(options.max_seconds) + " s reached" + counts;
  } else if (run.reason() == StopReason::kBudget || last_result == NLOPT_MAXEVAL_REACHED) {
    res.status = OptimizeStatus::kBudgetExhausted;
    res.message = "evaluation budget used" + counts;
  } else if (last_result == NLOPT_MAXTIME_REACHED) {
    res.status = OptimizeStatus::kTimeLimit;
    res.message = "time limit of " + number(options.max_seconds) + " s reached" + counts;
  } else if (last_result == NLOPT_ROUNDOFF_LIMITED) {
    res.status = OptimizeStatus::kRoundoffLimited;
    res.message = "local polish stopped on round-off" + counts;
  } else if (last_result == NLOPT_FAILURE) {  // a gradient stage's soft failure (above)
    res.status = OptimizeStatus::kRoundoffLimited;
    res.message =
        "the last gradient run stopped without progress (NLOPT_FAILURE, e.g. a failed "
        "line search at a kink)" +
        counts;
  } else {
    res.status = OptimizeStatus::kConverged;
    res.message = "converged (" + result_name(last_result) + ")" + counts;
  }
  res.message += recheck_note;
  return res;
}

}  // namespace hisnet::optimization
