#pragma once
/// \file
/// How far is the best network from the best passive device (docs/DESIGN.md, "The passive
/// bound"; docs/MODEL.md §7.4): the study's cost and constraint optimised over every passive
/// branch impedance Z_N of McMillan degree <= n at the accumulator inlet, in series with C_A as
/// every candidate is. Two families cover degree n (runtime/models/passive_impedance.h): n states,
/// and n - 1 states with a series L s term; each is searched in its unconstrained parameters (a
/// certified search of independent start sets: Latin-hypercube samples, LD_SLSQP polishes on
/// gradients and zoom rounds), with the optima of the study's networks of at most n reactive
/// elements mapped exactly into it (study/network_storage_form.h) as its warm set, so the result is
/// never worse than any of them: J*_n is the best passive design *found* (an upper estimate of the
/// true infimum), certified when independent sets that never saw a network reach it too. The
/// optimum is checked for passivity independently of the parametrisation (the positive-real lemma
/// with its storage, and Re Z(jw) >= 0 on a dense grid).

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/models/passive_impedance.h"
#include "study/design_study.h"

namespace hisnet::study {

struct BoundOptions {
  int degree = 2;  ///< McMillan degree n of Z_N, [1, 4]
  /// Cap on one family's evaluations; 0 = 7 start sets of 1000 + 400 per variable (the warm set
  /// and at most six independent ones).
  int evaluations = 0;
  double w0 = 20.0;  ///< normalising frequency (rad/s) of the parametrisation, > 0
  /// Start from the study's networks (exactly mapped); false: the search alone (a check of it).
  bool warm_starts = true;
  /// Local polishes by LD_SLSQP on gradients (the simulation's adjoint, the parametrisation's
  /// central differences); false: LN_COBYLA, derivative-free.
  bool gradients = true;
  void validate() const;  ///< throws OptionError (name, value, range)
  nlohmann::ordered_json to_json() const;
};

/// One family's search.
struct BoundFamilyResult {
  int states = 0;
  bool improper = false;
  bool feasible = false;
  double J = 0.0;          ///< N (inf when nothing feasible)
  double peak_roll = 0.0;  ///< rad
  double C_A = 0.0;
  std::vector<double> parameters;  ///< u in [-1, 1] (PassiveImpedanceFamily order)
  runtime::PassiveRealisation realisation;
  std::string start;     ///< the warm start its optimum is ("N17", ...), or "search"
  double start_J = 0.0;  ///< J of the best warm start (inf when none)
  int evaluations = 0;
  double seconds = 0.0;
  std::string status;
  /// The certified search's verdict: >= 3 independent start sets (without the networks) reach
  /// J within 0.05 %; spread_pct of the third best; the best J of an independent set.
  bool certified = false;
  double spread_pct = 0.0;
  int agreeing_sets = 0;
  double independent_J = std::numeric_limits<double>::infinity();
  int warm_starts = 0;                ///< networks mapped into the family (its warm set)
  std::vector<std::string> unmapped;  ///< networks of the degree that could not be mapped
};

struct BoundReport {
  BoundOptions options;
  double J_ref = 0.0, theta_ref = 0.0;  ///< the benchmark as is
  std::vector<BoundFamilyResult> families;
  int best_family = -1;  ///< index of the lowest feasible J, -1 when none
  /// The best network of the study with at most `degree` reactive elements (its id, network,
  /// J), empty id when none is feasible.
  std::string network_id, network;
  double network_J = 0.0;
  double headroom_pct = 0.0;  ///< 100 (network_J - J*) / network_J
  /// The bound's Z_N(s) = num/den (SI, ascending powers), its poles and zeros (rad/s).
  runtime::ImpedancePolynomials impedance;
  std::vector<std::complex<double>> poles, zeros;
  /// The positive-real lemma with the storage, in normalised units (<= 0 to rounding: passive).
  double storage_violation = 0.0;
  double min_real_part_ratio = 0.0;  ///< min Re Z/|Z| over 1e-2..1e4 rad/s (>= 0: passive)
  /// The bound is met by the network within 0.05 % (the search's own tolerance).
  bool met = false;
  /// The network is better than J* beyond the tolerance: it was not in the family (an unmapped
  /// warm start, BoundFamilyResult::unmapped), so J* is no bound for it.
  bool network_beats_bound = false;
  double seconds = 0.0;

  const BoundFamilyResult* best() const {
    return best_family >= 0 ? &families[static_cast<std::size_t>(best_family)] : nullptr;
  }
  nlohmann::ordered_json to_json() const;
};

/// Reactive elements (I and C) of a network text; INT_MAX for a text that is not a
/// series-parallel expression (a netlist).
int reactive_elements(const std::string& network);

/// The bound of `options.degree` after a finished study `design` of `candidates` (their optima
/// are the warm starts and the comparison). Threads: design.options.threads (the families in
/// parallel). Throws OptionError for bad options.
BoundReport run_bound(const DesignReport& design, const std::vector<DesignCandidate>& candidates,
                      const BoundOptions& options);

}  // namespace hisnet::study
