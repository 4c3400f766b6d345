#pragma once
/// \file
/// A search that says what it knows (docs/DESIGN.md, "Certified search"): the staged optimiser
/// (optimizer.h) is run from several independent *start sets*, each a seeded Latin-hypercube
/// sample of the unit box followed by local polishes from its best distinct points, then
/// `zoom_rounds` rounds of the same in a box of half-width `zoom_radius` (in log-normalised
/// units) around the set's best point: the peak cost's good basins are narrow in the full
/// box (N17's best basin spans a tenth of a decade in I), and a sample of the whole box
/// seldom lands in one. An extra
/// *warm set* polishes the given warm starts (e.g. the optima of simpler networks mapped into
/// this one's variables) and never counts towards the certificate.
///
/// The answer is the best feasible point over every set. It is *certified* when at least
/// `start_sets` of the independent sets reach it within `tolerance` (relative in f): the same
/// optimum found again and again from unrelated starts. Sets are added until the certificate
/// holds, `max_sets` sets were run, or the evaluation cap is used up.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/optimization/optimizer.h"

namespace hisnet::optimization {

struct CertifiedSearchOptions {
  int start_sets = 3;           ///< k: independent sets that must agree (>= 1)
  double tolerance = 5e-4;      ///< relative agreement in f, (0, 0.1]
  int max_sets = 8;             ///< independent sets run at most (>= start_sets)
  int max_evaluations = 50000;  ///< cap over all sets and the warm set (>= 10 per set)
  int set_evaluations = 1500;   ///< evaluations of one set (>= 10)
  std::uint64_t seed = 1;       ///< set s uses a seed mixed from this and s
  int zoom_rounds = 3;          ///< refinement rounds of a set around its best point, [0, 10]
  double zoom_radius = 0.1;     ///< half-width of the zoom box in u = log-normalised, (0, 0.5]
  double zoom_fraction = 0.5;   ///< share of a set's evaluations for its zoom rounds, [0, 0.9]
  /// Evaluations of a last LD_SLSQP polish of every set from its best point, taken from the
  /// set's; only when set.evaluate_with_gradient is given. 0 = none. [0, 10000].
  int polish_evaluations = 0;
  /// Settings of every set; max_evaluations, seed and start_points are set per set.
  OptimizerOptions set;
  /// Warm starts (physical values, Variable order); empty: no warm set.
  std::vector<std::vector<double>> warm_starts;

  /// Throws runtime::OptionError naming the option, its value and the allowed range.
  void validate() const;
};

/// The outcome of one set.
struct StartSetOutcome {
  bool warm = false;  ///< the warm set (not independent)
  std::uint64_t seed = 0;
  bool feasible = false;
  double f = 0.0;  ///< best feasible f of the set (+inf when none)
  int evaluations = 0;
  std::string status;
};

struct CertifiedSearchResult {
  OptimizeResult best;  ///< the result of the set with the best feasible point
  bool certified = false;
  /// 100 (f_k - f*) / f*: f_k the k-th best independent set, f* the overall best; +inf when
  /// fewer than k independent sets found a feasible point.
  double spread_pct = 0.0;
  int agreeing_sets = 0;  ///< independent sets within tolerance of f*
  int evaluations = 0;    ///< over all sets
  double seconds = 0.0;
  std::vector<StartSetOutcome> sets;  ///< in run order (the warm set first when given)
  std::string message;                ///< what the certificate says, in words
};

/// Runs the sets. Throws runtime::OptionError for bad options (before any evaluation).
CertifiedSearchResult certified_search(const std::vector<Variable>& variables,
                                       const EvaluationFunction& evaluate,
                                       const CertifiedSearchOptions& options);

}  // namespace hisnet::optimization
