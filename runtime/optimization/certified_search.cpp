#include "runtime/optimization/certified_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::optimization {

using runtime::OptionError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t mix(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 0x632BE59BD9B4E019ULL));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// A percentage for messages: three significant digits.
std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", v);
  return buf;
}

void require(bool ok, const std::string& name, double value, const std::string& range) {
  if (!ok) {
    throw OptionError(name, runtime::format_number(value) + " is out of range (" + range + ")");
  }
}

// a is a better answer than b: usable and feasible first, then f (or the violation).
bool better(const OptimizeResult& a, const OptimizeResult& b) {
  if (a.usable() != b.usable()) return a.usable();
  if (a.usable()) return a.f < b.f;
  return a.g < b.g;
}

// A follow-up run of the same set: its counts add up, and its point replaces best when better.
void absorb(OptimizeResult& best, OptimizeResult next) {
  next.evaluations += best.evaluations;
  next.failed_evaluations += best.failed_evaluations;
  next.seconds += best.seconds;
  if (better(next, best)) {
    best = std::move(next);
  } else {
    best.evaluations = next.evaluations;
    best.failed_evaluations = next.failed_evaluations;
    best.seconds = next.seconds;
  }
}

StartSetOutcome outcome_of(const OptimizeResult& r, bool warm, std::uint64_t seed) {
  return {warm, seed, r.usable(), r.usable() ? r.f : kInf, r.evaluations, to_string(r.status)};
}

// The certificate over the independent sets: f* over all sets, the k-th best independent f.
void certify(CertifiedSearchResult& out, const CertifiedSearchOptions& o) {
  const double f_star = out.best.usable() ? out.best.f : kInf;
  std::vector<double> fs;
  for (const auto& s : out.sets) {
    if (!s.warm) fs.push_back(s.f);
  }
  std::sort(fs.begin(), fs.end());
  out.agreeing_sets = 0;
  for (double f : fs) {
    if (std::isfinite(f_star) && f <= f_star + o.tolerance * std::abs(f_star)) ++out.agreeing_sets;
  }
  const auto k = static_cast<std::size_t>(o.start_sets);
  out.spread_pct = (std::isfinite(f_star) && fs.size() >= k && std::isfinite(fs[k - 1]))
                       ? 100.0 * (fs[k - 1] - f_star) / std::abs(f_star)
                       : kInf;
  out.certified = out.agreeing_sets >= o.start_sets;
}

// The variables with bounds narrowed to a box of half-width r (in u) around x.
std::vector<Variable> zoom_box(const std::vector<Variable>& vars, const std::vector<double>& x,
                               double r) {
  std::vector<Variable> out = vars;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const double u = to_unit(vars[i], x[i]);
    out[i].lower = from_unit(vars[i], std::max(0.0, u - r));
    out[i].upper = from_unit(vars[i], std::min(1.0, u + r));
    if (!(out[i].upper > out[i].lower)) out[i] = vars[i];
    out[i].initial = std::clamp(x[i], out[i].lower, out[i].upper);
  }
  return out;
}

// An optimum that wants an element at its limit (R -> 0, C -> inf, ...) lies on a bound, but
// the cost is nearly flat in that direction and the local runs stop short of it, at a J a few
// 0.01 % above the bound's. Snap every variable within kSnap (in u) of a bound onto it and
// polish briefly from there; keep it only when better. Sets then agree on such optima.
constexpr double kSnap = 0.15;
int snap_budget(std::size_t n) { return 40 + 20 * static_cast<int>(n); }
void snap_to_bounds(const std::vector<Variable>& vars, const EvaluationFunction& evaluate,
                    const OptimizerOptions& s, std::uint64_t seed, OptimizeResult& best) {
  if (!best.usable() || best.x.size() != vars.size()) return;
  std::vector<double> x = best.x;
  bool moved = false;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const double u = to_unit(vars[i], x[i]);
    if (u > 0.0 && u < kSnap) {
      x[i] = vars[i].lower;
      moved = true;
    } else if (u < 1.0 && u > 1.0 - kSnap) {
      x[i] = vars[i].upper;
      moved = true;
    }
  }
  if (!moved) return;
  OptimizerOptions p = s;
  p.global = GlobalAlgorithm::kNone;
  p.local_starts = 1;
  p.use_full_budget = false;
  p.local_initial_step = std::min(p.local_initial_step, 0.01);
  p.max_evaluations = snap_budget(vars.size());
  p.seed = mix(seed, 99);
  p.start_points = {x};
  absorb(best, optimize(vars, evaluate, p));
}

// One independent start set: the full box, then zoom rounds around its best point. The set's
// result is its best; bound hits refer to the full box.
OptimizeResult run_set(const std::vector<Variable>& vars, const EvaluationFunction& evaluate,
                       const CertifiedSearchOptions& o, std::uint64_t seed, int evaluations) {
  OptimizerOptions s = o.set;
  // The snap polish's evaluations come out of the set's, when the set is large enough.
  const int snap = snap_budget(vars.size());
  const bool snapping = evaluations >= 4 * snap;
  if (snapping) evaluations -= snap;
  const bool polishing = o.polish_evaluations >= 10 && o.set.evaluate_with_gradient &&
                         evaluations >= 4 * o.polish_evaluations;
  if (polishing) evaluations -= o.polish_evaluations;
  const int zoom_total = o.zoom_rounds > 0 ? static_cast<int>(o.zoom_fraction * evaluations) : 0;
  s.max_evaluations = std::max(10, evaluations - zoom_total);
  s.seed = seed;
  s.start_points.clear();
  OptimizeResult best = optimize(vars, evaluate, s);
  const int per_round = o.zoom_rounds > 0 ? zoom_total / o.zoom_rounds : 0;
  for (int round = 0; round < o.zoom_rounds && per_round >= 10; ++round) {
    if (best.x.empty() || best.status == OptimizeStatus::kObjectiveFailed ||
        best.status == OptimizeStatus::kNloptFailure) {
      break;
    }
    OptimizerOptions z = s;
    z.max_evaluations = per_round;
    z.seed = mix(seed, static_cast<std::uint64_t>(round + 1));
    z.start_points = {best.x};
    const double r = o.zoom_radius / static_cast<double>(1 << round);
    absorb(best, optimize(zoom_box(vars, best.x, r), evaluate, z));
  }
  if (snapping) snap_to_bounds(vars, evaluate, s, seed, best);
  if (polishing && best.usable() && best.x.size() == vars.size()) {
    // Exact gradients find the local optimum's vertex (where the active peaks and the roll
    // constraint meet) that the derivative-free runs approach only to ~0.01 %.
    OptimizerOptions p = s;
    p.global = GlobalAlgorithm::kNone;
    p.local = LocalAlgorithm::kSlsqp;
    p.local_starts = 1;
    p.use_full_budget = false;
    p.max_evaluations = o.polish_evaluations;
    p.seed = mix(seed, 98);
    p.start_points = {best.x};
    absorb(best, optimize(vars, evaluate, p));
  }
  for (std::size_t i = 0; i < vars.size() && i < best.x.size(); ++i) {
    const double u = to_unit(vars[i], best.x[i]);
    best.on_bound[i] = u <= s.bound_tolerance         ? BoundHit::kLower
                       : u >= 1.0 - s.bound_tolerance ? BoundHit::kUpper
                                                      : BoundHit::kNone;
  }
  return best;
}

}  // namespace

void CertifiedSearchOptions::validate() const {
  require(start_sets >= 1 && start_sets <= 100, "start sets", start_sets, "[1, 100]");
  require(std::isfinite(tolerance) && tolerance > 0 && tolerance <= 0.1, "certificate tolerance",
          tolerance, "(0, 0.1], relative");
  require(max_sets >= start_sets && max_sets <= 1000, "max sets", max_sets,
          "[start sets = " + std::to_string(start_sets) + ", 1000]");
  require(set_evaluations >= 10 && set_evaluations <= 100000000, "evaluations per start set",
          set_evaluations, "[10, 1e8]");
  require(max_evaluations >= set_evaluations && max_evaluations <= 1000000000,
          "evaluation cap (budget)", max_evaluations,
          "[evaluations per start set = " + std::to_string(set_evaluations) + ", 1e9]");
  require(zoom_rounds >= 0 && zoom_rounds <= 10, "zoom rounds", zoom_rounds, "[0, 10]");
  require(std::isfinite(zoom_radius) && zoom_radius > 0 && zoom_radius <= 0.5, "zoom radius",
          zoom_radius, "(0, 0.5]");
  require(std::isfinite(zoom_fraction) && zoom_fraction >= 0 && zoom_fraction <= 0.9,
          "zoom fraction", zoom_fraction, "[0, 0.9]");
  require(polish_evaluations >= 0 && polish_evaluations <= 10000, "gradient polish",
          polish_evaluations, "[0, 10000] evaluations");
  OptimizerOptions s = set;
  s.max_evaluations = set_evaluations;
  s.validate();
}

CertifiedSearchResult certified_search(const std::vector<Variable>& variables,
                                       const EvaluationFunction& evaluate,
                                       const CertifiedSearchOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  CertifiedSearchResult out;
  bool have_best = false;
  auto take = [&](const OptimizeResult& r, bool warm, std::uint64_t seed) {
    out.sets.push_back(outcome_of(r, warm, seed));
    out.evaluations += r.evaluations;
    if (!have_best || better(r, out.best)) {
      out.best = r;
      have_best = true;
    }
  };
  auto stopped = [&](const OptimizeResult& r) {
    return r.status == OptimizeStatus::kObjectiveFailed ||
           r.status == OptimizeStatus::kNloptFailure;
  };

  if (!options.warm_starts.empty()) {
    OptimizerOptions w = options.set;
    w.global = GlobalAlgorithm::kNone;
    w.use_full_budget = false;
    // Warm starts sit next to their optimum, usually on the roll constraint: a short first step
    // keeps the polish in that basin.
    w.local_initial_step = std::min(w.local_initial_step, 0.01);
    w.local_starts = static_cast<int>(options.warm_starts.size());
    w.start_points = options.warm_starts;
    w.max_evaluations = options.set_evaluations;
    w.seed = mix(options.seed, 0);
    const OptimizeResult r = optimize(variables, evaluate, w);
    take(r, true, w.seed);
    if (stopped(r)) {
      out.message = "stopped in the warm set: " + r.message;
      out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return out;
    }
  }
  int independent = 0;
  while (independent < options.max_sets) {
    const int left = options.max_evaluations - out.evaluations;
    if (left < std::max(10, options.set_evaluations / 2)) break;
    const std::uint64_t seed = mix(options.seed, static_cast<std::uint64_t>(++independent));
    const OptimizeResult r =
        run_set(variables, evaluate, options, seed, std::min(options.set_evaluations, left));
    take(r, false, seed);
    if (stopped(r)) break;
    certify(out, options);
    if (out.certified) break;
  }
  certify(out, options);
  const std::string k = std::to_string(options.start_sets);
  const std::string tol = percent(100.0 * options.tolerance);
  if (out.certified) {
    out.message = "certified: " + std::to_string(out.agreeing_sets) + " of " +
                  std::to_string(independent) + " independent start sets agree within " + tol;
  } else if (!out.best.usable()) {
    out.message = "no usable feasible point in " + std::to_string(out.sets.size()) +
                  " start sets: " + out.best.message;
  } else {
    out.message = "not certified: " + std::to_string(out.agreeing_sets) + " of " +
                  std::to_string(independent) + " independent start sets reach the best within " +
                  tol + " (" + k + " needed; spread " + percent(out.spread_pct) + ")";
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace hisnet::optimization
