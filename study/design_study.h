#pragma once
/// \file
/// The network-level design study (docs/MODEL.md §5, §7; docs/DESIGN.md): every candidate
/// NetworkModel has its element values and C_A optimised in log space within bounds, to minimise
/// the bump cost J (peak or RMS of the total right strut force F_R) subject to peak |theta| in
/// the fishhook <= that of the un-optimised benchmark. Pipelines A and B share one branch
/// (symmetry). The benchmark is evaluated as is and also optimised the same way ("optimised
/// benchmark", R and C_A free). Candidates run in parallel (job_runner.h), simpler ones first
/// (the limit lattice), family members after their representative; each finished one is
/// appended to the result store, so an interrupted study resumes without recomputing them.

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"
#include "study/candidate_result.h"
#include "study/design_options.h"
#include "study/family_distinction.h"
#include "study/result_store.h"

namespace hisnet::study {

/// What the study reports as it goes (called under a lock, from worker threads).
struct DesignProgress {
  int done = 0;
  int total = 0;
  const CandidateResult* last = nullptr;  ///< the candidate just finished
};
using ProgressFunction = std::function<void(const DesignProgress&)>;

struct DesignReport {
  runtime::VehicleParameters vehicle;
  DesignOptions options;
  double theta_ref_deg = 0.0;  ///< peak roll of the benchmark as is (the constraint)
  CandidateResult benchmark;
  CandidateResult optimised_benchmark;
  std::vector<CandidateResult> candidates;  ///< input order
  std::vector<std::size_t> ranking;         ///< candidate indices, best first
  std::optional<std::size_t> best;          ///< best usable feasible candidate, if any
  /// Candidates (indices) whose J is within the search's uncertainty of the best's: the larger
  /// of the certificate tolerance and both spreads (an uncertified candidate with no spread
  /// always ties). The best is named alone only when this is empty.
  std::vector<std::size_t> tied_with_best;
  /// How the candidates' families (their `family` marks) are told apart: empty when no
  /// candidate carries a family mark.
  FamilySeparation family_separation;
  int reused = 0;        ///< results taken from the result store
  double seconds = 0.0;  ///< wall time of the study
  int threads = 0;       ///< threads used
};

/// A simpler candidate that this one contains as a limit (enumeration/limit_lattice.h).
struct LimitLink {
  std::size_t candidate = 0;  ///< index of the simpler candidate in the study's list
  std::string element;        ///< this candidate's element that vanishes
  bool to_upper = false;      ///< it goes to its upper bound (value -> inf), else the lower
  /// This candidate's other elements -> the simpler one's parameter names (C_A maps to C_A).
  std::map<std::string, std::string> names;
};

/// One candidate of a study.
struct DesignCandidate {
  runtime::NetworkModel model;
  std::string id;      ///< id in the report (e.g. the enumeration id); empty = model.id()
  std::string family;  ///< family id from enumeration/ (may be empty)
  /// The simpler candidates it contains: solved first, their optima are its warm starts, and
  /// its J is never reported worse than theirs.
  std::vector<LimitLink> limits;

  const std::string& report_id() const { return id.empty() ? model.id() : id; }
};

/// Runs the study. `benchmark` is the reference model (the benchmark role: parameters R, C_A,
/// bound to the vehicle's R_a and C_A); `candidates` are the networks to optimise (report ids
/// unique, "benchmark" and "optimised_benchmark" reserved). `store` may be null (no resume); it
/// must have format kDesignResultFormat. Throws OptionError for bad options (before any
/// optimisation) and ModelError when the benchmark itself cannot be evaluated (unstable or
/// non-finite). A candidate (or the optimised benchmark) whose job throws does not end the
/// study: its result has status "failed" and the message; it is stored, and a later run on the
/// same store retries it and every job that depended on it (docs/DESIGN.md, "A candidate that
/// fails").
DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<DesignCandidate>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        ResultStore* store = nullptr, const ProgressFunction& progress = {});

/// The same for models under their own ids, with optional family marks (one per model).
DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<runtime::NetworkModel>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        ResultStore* store = nullptr, const ProgressFunction& progress = {},
                        const std::vector<std::string>& families = {});

/// One candidate alone (e.g. the linear start of a realisation): the benchmark evaluated as the
/// reference, the candidate optimised exactly as in run_design, without the optimised
/// benchmark. The report holds the benchmark, theta_ref_deg and the one candidate (ranked).
DesignReport optimise_candidate(const runtime::NetworkModel& benchmark,
                                const DesignCandidate& candidate,
                                const runtime::VehicleParameters& vehicle,
                                const DesignOptions& options);

/// The candidate whose model and result realise candidate i's optimum: i itself, or, when i's
/// optimum is one of its limits (CandidateResult::at_limit), that limit's (followed through).
std::size_t realising_candidate(const DesignReport& report, std::size_t i);

}  // namespace hisnet::study
