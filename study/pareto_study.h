#pragma once
/// \file
/// Pareto fronts of a finished network-level study (docs/DESIGN.md, "Pareto fronts"): the front
/// of the optimised benchmark and of each chosen candidate (pareto_front.h), swept in parallel
/// from the study's optima and kept in a result store (resumable), and their non-dominated
/// envelope: at each roll limit of the shared grid, the least J of any front and the design
/// that owns it. The designs that own part of the envelope are the Pareto-optimal ones.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/design_study.h"
#include "study/pareto_front.h"
#include "study/result_store.h"

namespace hisnet::study {

/// The envelope at one roll limit.
struct EnvelopePoint {
  double roll_ratio = 1.0;
  double roll_limit = 0.0;  ///< rad
  double J = 0.0;           ///< N (inf when no front is feasible there)
  std::string owner;        ///< id of the front that attains it ("" when none)
};

/// The least feasible J of the fronts at each grid point (all fronts share one grid) and its
/// owner; a tie within 1e-9 relative goes to the front listed first. Throws ModelError when the
/// fronts' grids differ.
std::vector<EnvelopePoint> envelope_of(const std::vector<ParetoFront>& fronts);

/// The owners of the envelope, each once, in the order of the roll limits they first own.
std::vector<std::string> pareto_optimal_ids(const std::vector<EnvelopePoint>& envelope);

struct ParetoReport {
  ParetoOptions options;
  /// What J is: "peak |F_R|" (the default), "RMS F_tR", ... (the study's CostOptions).
  std::string objective;
  std::string objective_unit;  ///< "N", "m" or "m/s^2"
  /// Where J is measured: "the bump" or "the ISO 8608 class C road at 20 m/s" (stationary RMS).
  std::string load_case;
  ParetoReferences ref;             ///< the un-optimised benchmark's J and peak roll
  std::vector<ParetoFront> fronts;  ///< the optimised benchmark's, then the candidates' (ranked)
  std::vector<EnvelopePoint> envelope;
  std::vector<std::string> pareto_optimal;
  int reused = 0;
  int threads = 0;
  double seconds = 0.0;

  nlohmann::ordered_json to_json() const;
};

/// What run_pareto reports as it goes (called under a lock).
using ParetoProgress = std::function<void(int done, int total, const ParetoFront& last)>;

/// Sweeps the front of the optimised benchmark and of the candidates `chosen` (indices into
/// design.candidates, which must be `candidates`' results), each from its optimum in `design`.
/// `store` (format kParetoFrontFormat; may be null) keeps finished fronts by a hash of the
/// optimum's config hash and the Pareto options, so an interrupted run resumes. Throws
/// OptionError for bad options or indices.
ParetoReport run_pareto(const DesignReport& design, const runtime::NetworkModel& benchmark,
                        const std::vector<DesignCandidate>& candidates,
                        const std::vector<std::size_t>& chosen, const ParetoOptions& options,
                        ResultStore* store = nullptr, const ParetoProgress& progress = {});

}  // namespace hisnet::study
