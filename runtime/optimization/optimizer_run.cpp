#include "runtime/optimization/optimizer_run.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <utility>
#include "runtime/optimization/optimizer_number.h"

namespace hisnet::optimization {

std::uint64_t stage_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

OptimizationRun::OptimizationRun(const std::vector<Variable>& variables,
                                 const EvaluationFunction& evaluate,
                                 const OptimizerOptions& options)
    : vars_(variables),
      evaluate_(evaluate),
      opt_(options),
      start_(std::chrono::steady_clock::now()),
      budget_(options.max_evaluations - 1) {}  // one evaluation is kept for the re-check

double OptimizationRun::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

int OptimizationRun::remaining() const { return std::max(0, budget_ - evaluations_); }

std::vector<double> OptimizationRun::to_x(const double* u) const {
  std::vector<double> x(n());
  for (std::size_t i = 0; i < n(); ++i) x[i] = from_unit(vars_[i], u[i]);
  return x;
}

unsigned OptimizationRun::constraint_count() const {
  return 1u + static_cast<unsigned>(opt_.extra_constraints);
}

unsigned OptimizationRun::epigraph_count() const {
  return mode_.epigraph ? static_cast<unsigned>(opt_.objective_parts) : 0u;
}

const Record& OptimizationRun::point(const double* u, bool with_gradient) {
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

double OptimizationRun::objective_value(const double* u, double* grad) {
  const std::size_t nn = n();
  if (mode_.epigraph) {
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
    return mode_.penalty ? opt_.failure_objective + opt_.penalty_weight * opt_.failure_constraint
                         : opt_.failure_objective;
  }
  if (!mode_.penalty) return r.f;
  double violation = 0.0;  // exact (L1) penalty
  for (double g : r.gs) violation += std::max(0.0, g);
  return r.f + opt_.penalty_weight * violation;
}

void OptimizationRun::constraint_values(const double* u, unsigned m, double* out, double* grad) {
  const Record& r = point(u, grad != nullptr);
  const unsigned c = constraint_count();
  const std::size_t nn = n(), width = mode_.epigraph ? nn + 1 : nn;
  const std::size_t parts = r.fs.size();
  for (unsigned i = 0; i < m; ++i) {
    if (!r.ok) {
      out[i] = opt_.failure_constraint;
    } else {
      out[i] = i < c ? r.gs[i] + mode_.constraint_margin : r.fs[i - c] - u[nn];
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

bool OptimizationRun::evaluate_direct(Record& r, bool allow_reserved) {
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

void OptimizationRun::penalise(Record& r) const {
  r.f = opt_.failure_objective;
  r.g = opt_.failure_constraint;
  r.gs.assign(constraint_count(), opt_.failure_constraint);
  r.ok = false;
}

void OptimizationRun::stop(StopReason reason, std::string message) {
  if (reason_ == StopReason::kNone) {
    reason_ = reason;
    failure_ = std::move(message);
  }
  if (current_) nlopt_force_stop(current_);
}

void OptimizationRun::evaluate_at(Record& r, bool with_gradient) {
  ++evaluations_;
  const std::vector<double> x = to_x(r.u.data());
  r.grad.clear();
  try {
    last_raw_ = with_gradient ? opt_.evaluate_with_gradient(std::span<const double>(x))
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
  if (!shapes_ok(x)) {
    penalise(r);
    return;
  }
  bool finite = std::isfinite(last_raw_.f) && std::isfinite(last_raw_.g);
  for (double g : last_raw_.g_extra) finite = finite && std::isfinite(g);
  for (double f : last_raw_.f_parts) finite = finite && std::isfinite(f);
  r.ok = last_raw_.ok && finite;
  if (!r.ok) {
    ++failed_;
    if (first_failure_.empty()) {
      first_failure_ =
          describe(x) + ": " +
          (!last_raw_.ok ? (last_raw_.message.empty() ? std::string("not ok") : last_raw_.message)
                         : "non-finite f = " + detail::message_number(last_raw_.f) +
                               ", g = " + detail::message_number(last_raw_.g));
    }
    penalise(r);
    return;
  }
  r.f = last_raw_.f;
  r.fs = last_raw_.f_parts;
  r.gs.assign(1, last_raw_.g);
  r.gs.insert(r.gs.end(), last_raw_.g_extra.begin(), last_raw_.g_extra.end());
  r.g = *std::max_element(r.gs.begin(), r.gs.end());
  if (with_gradient && !store_gradient(r, x)) return;
  record(r);
}

// The sizes of an ok evaluation's extra constraints and objective parts; f becomes the parts'
// maximum. A wrong size stops the run with its reason.
bool OptimizationRun::shapes_ok(const std::vector<double>& x) {
  if (!last_raw_.ok) return true;
  if (last_raw_.g_extra.size() != static_cast<std::size_t>(opt_.extra_constraints)) {
    stop(StopReason::kObjectiveFailed,
         describe(x) + " returned " + std::to_string(last_raw_.g_extra.size()) +
             " extra constraint values; the optimiser expects " +
             std::to_string(opt_.extra_constraints) + " (OptimizerOptions::extra_constraints)");
    return false;
  }
  if (opt_.objective_parts > 0) {
    if (last_raw_.f_parts.size() != static_cast<std::size_t>(opt_.objective_parts)) {
      stop(StopReason::kObjectiveFailed,
           describe(x) + " returned " + std::to_string(last_raw_.f_parts.size()) +
               " objective parts; the optimiser expects " + std::to_string(opt_.objective_parts) +
               " (OptimizerOptions::objective_parts)");
      return false;
    }
    last_raw_.f = *std::max_element(last_raw_.f_parts.begin(), last_raw_.f_parts.end());
  }
  return true;
}

// Record::grad from last_raw_'s physical-x gradients: d/du_i = d/dx_i x_i ln(hi_i / lo_i)
// (u is log-normalised). A missing or non-finite gradient stops the run with its reason.
bool OptimizationRun::store_gradient(Record& r, const std::vector<double>& x) {
  const std::size_t nn = n(), parts = r.fs.size(), cons = r.gs.size();
  std::vector<const std::vector<double>*> rows;
  rows.push_back(&last_raw_.df);
  for (const auto& d : last_raw_.df_parts) rows.push_back(&d);
  rows.push_back(&last_raw_.dg);
  for (const auto& d : last_raw_.dg_extra) rows.push_back(&d);
  const bool need_df = parts == 0;
  bool shapes = last_raw_.df_parts.size() == parts && last_raw_.dg_extra.size() + 1 == cons;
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

// An ok point: archived (while the global stage runs) and compared with the best ones.
void OptimizationRun::record(const Record& r) {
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

std::string OptimizationRun::describe(const std::vector<double>& x) const {
  std::string s = "evaluation at (";
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i) s += ", ";
    s += vars_[i].name + " = " + detail::message_number(x[i]);
  }
  return s + ")";
}

double objective_callback(unsigned, const double* u, double* grad, void* data) noexcept {
  return static_cast<OptimizationRun*>(data)->objective_value(u, grad);
}

void constraints_callback(unsigned m, double* result, unsigned, const double* u, double* grad,
                          void* data) noexcept {
  static_cast<OptimizationRun*>(data)->constraint_values(u, m, result, grad);
}

}  // namespace hisnet::optimization
