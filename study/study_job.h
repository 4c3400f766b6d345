#pragma once
/// \file
/// Internal to the design study (design_study.cpp and the files it is split into): one job of
/// the study, the references every job is measured against, and the pieces of the study that
/// read a job's neighbours (its limits, its family's representative).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "runtime/models/network_model.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/optimization/point_cost.h"
#include "runtime/vehicle/parameters.h"
#include "study/candidate_result.h"
#include "study/design_options.h"
#include "study/design_problem.h"
#include "study/design_study.h"

namespace hisnet::study::detail {

struct Job {
  const runtime::NetworkModel* model;
  std::string role;
  std::string id;
  std::string family;
  CandidateResult* out;
  std::vector<LimitLink> limits;  // candidate indices shifted to job indices
  /// The job of this candidate's family representative (another member of its family), whose
  /// optimum this one realises instead of being optimised (docs/DESIGN.md, "Families").
  std::optional<std::size_t> family_source;
};

/// The un-optimised benchmark's J (N) and peak roll (rad): the cost scale and the constraint;
/// on the full car also its peak pitch in braking and warp stiffness (the other constraints).
struct References {
  double J = 0.0;
  double theta = 0.0;
  FullCarReferences full_car;
};

/// An evaluated point meets the study's constraints: peak roll, and on the full car peak pitch
/// and warp stiffness, no higher than the benchmark's.
bool meets_constraints(const optimization::PointCost& c, const References& ref);

/// What every job needs besides its neighbours.
struct StudyContext {
  const runtime::VehicleParameters& vehicle;
  const DesignOptions& options;
  const optimization::DesignEvaluator& evaluator;
  References ref;
};

/// A result of the job with its identity filled in (id, network, role, family, parameters).
CandidateResult result_of(const Job& job);

/// J, peak roll and the constraint margins of one evaluated point into r (and, for a full-car
/// point, its peak pitch and warp stiffness).
void fill_point(CandidateResult& r, const optimization::PointCost& c, const References& ref);

/// The job's variables: bounds by parameter kind (the optimised benchmark's are the defaults
/// unless DesignOptions::bound_benchmark), start values at the vehicle's R_a and C_A.
std::vector<optimization::Variable> variables_of(const Job& job, const StudyContext& ctx);

// ----- the limit lattice (limit_links.cpp; docs/DESIGN.md, "Limit lattice") ------------------

/// The optimum of each simpler candidate mapped into this one's variables.
std::vector<std::vector<double>> warm_starts(const Job& job, const std::vector<Job>& jobs,
                                             const std::vector<optimization::Variable>& vars);
/// When a limit's optimum is better than r's, it becomes r's optimum (at_limit).
void adopt_better_limit(CandidateResult& r, const Job& job, const std::vector<Job>& jobs,
                        const runtime::VehicleParameters& vehicle);
/// The limits' ids, and the one an element on a bound leaves (reduces_to).
void record_limits(CandidateResult& r, const Job& job, const std::vector<Job>& jobs);
/// The job whose model and result realise job k's optimum: k, or the limit it is at (followed).
const Job& realising_job(const std::vector<Job>& jobs, std::size_t k);

// ----- one job (candidate_optimisation.cpp, family_member.cpp) ---------------------------------

/// Optimises the job's model by the certified search.
CandidateResult optimise_job(const Job& job, const std::vector<Job>& jobs, const StudyContext& ctx,
                             const std::string& hash,
                             const std::vector<std::vector<double>>& extra_starts = {},
                             const std::string& note = "");
/// A family member realising its representative's optimum, or nothing (why says why, best_fit
/// the closest values found).
std::optional<CandidateResult> realise_family_member(const Job& job, const std::vector<Job>& jobs,
                                                     const StudyContext& ctx,
                                                     const std::string& hash,
                                                     std::vector<double>& best_fit,
                                                     std::string& why);
/// A family member realises its representative's optimum when it can, else is optimised.
CandidateResult run_job(const Job& job, const std::vector<Job>& jobs, const StudyContext& ctx,
                        const std::string& hash);

// ----- failures (failed_job.cpp; docs/DESIGN.md, "A candidate that fails") -------------------

/// The environment variable of the test-only fault injection: the report ids it lists
/// (comma-separated) throw in run_job_or_failure instead of running. Unset in normal use.
inline constexpr const char* kFaultInjectionVariable = "HISNET_TEST_FAIL_CANDIDATES";

/// The result of a job that threw: status "failed", the exception's message, J and roll
/// infinite (null in JSON), not feasible, so that it ranks last and no job starts from it.
CandidateResult failed_result(const Job& job, const std::string& hash, const std::string& message,
                              double seconds);
/// run_job, or failed_result when it throws (any exception): one candidate's failure never
/// ends the study, on a thread of this process or on any MPI rank.
CandidateResult run_job_or_failure(const Job& job, const std::vector<Job>& jobs,
                                   const StudyContext& ctx, const std::string& hash);

// ----- ranking (ranking.cpp; docs/DESIGN.md, "Ranking and ties") --------------------------------

/// Improvements, ranking, best and ties of a finished report.
void rank(DesignReport& report, double J_bench);

}  // namespace hisnet::study::detail
