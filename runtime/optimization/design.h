#pragma once
/// \file
/// The network-level design study (docs/MODEL.md §5, §7): every candidate NetworkModel has its
/// element values and C_A optimised in log space within bounds, to minimise the bump cost J
/// (peak or RMS of the total right strut force F_R) subject to peak |theta| in the fishhook <=
/// that of the un-optimised benchmark. Pipelines A and B share one branch (symmetry). The
/// benchmark is evaluated as is and also optimised the same way ("optimised benchmark", R and
/// C_A free). Candidates run in parallel; each finished one is appended to runs.jsonl (one
/// fsync'd JSON line), so an interrupted study resumes without recomputing them.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/cost_evaluator.h"
#include "runtime/models/network_model.h"
#include "runtime/optimization/certified_search.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/optimization/family_distinction.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/parameters.h"

namespace hisnet::optimization {

/// [lower, upper] of one positive value (SI units).
struct ValueBounds {
  double lower = 0.0;
  double upper = 0.0;
};

/// Search bounds of the element values (docs/MODEL.md §7). A parameter's bounds come from
/// `overrides` by its exact name (e.g. "R1", "C_A"), else from its kind: the first letter of
/// an element name (R, I or C), or C_A for the accumulator.
struct DesignBounds {
  ValueBounds R{1e5, 1e11};      ///< resistance (Pa s/m^3)
  ValueBounds I{1e3, 1e10};      ///< inertance (kg/m^4)
  ValueBounds C{1e-13, 1e-7};    ///< compliance (m^3/Pa)
  ValueBounds C_A{5e-11, 2e-9};  ///< accumulator compliance (m^3/Pa)
  std::map<std::string, ValueBounds> overrides;

  /// Bounds of one parameter; throws OptionError for a name of no known kind.
  ValueBounds for_parameter(const std::string& name) const;
  /// Sets R, I, C, C_A, or an override for any other name. Throws OptionError when the bounds
  /// are not 0 < lower < upper < inf (the message names the parameter and the values).
  void set(const std::string& name, ValueBounds bounds);
  /// Throws OptionError naming the first bad entry.
  void validate() const;
};

/// Unit of a parameter by its kind ("Pa s/m^3", "kg/m^4", "m^3/Pa").
std::string parameter_unit(const std::string& name);

/// The settings of one start set of the study (docs/DESIGN.md): a Latin-hypercube sample of
/// 20 % of the set's evaluations, then LN_COBYLA from the best distinct points, each with both
/// roll constraints; tolerances suited to the kinked peak cost.
OptimizerOptions design_optimizer_defaults();

/// Evaluations of one start set for a problem of n variables (grows with n).
int default_set_evaluations(std::size_t n);

struct DesignOptions {
  runtime::CostOptions cost;  ///< load cases, step, hold, J norm (peak or RMS)
  DesignBounds bounds;
  /// Whether `bounds` also applies to the optimised benchmark. By default it is optimised within
  /// the default DesignBounds, so narrowing the candidates' ranges never handicaps the
  /// reference the improvements are measured against.
  bool bound_benchmark = false;
  /// Cap on the evaluations of one candidate over all its start sets (>= 10); the search stops
  /// earlier when the candidate is certified.
  int budget = 60000;
  int start_sets = 3;       ///< independent start sets that must agree (certificate), [1, 100]
  double tolerance = 5e-4;  ///< relative agreement of the start sets, (0, 0.1]
  int max_sets = 24;        ///< independent start sets run at most, [start_sets, 1000]
  /// Evaluations of one start set; 0 = default_set_evaluations(number of variables).
  int set_evaluations = 0;
  /// Evaluations of the gradient polish that ends every start set (LD_SLSQP from the set's
  /// best point with exact gradients, certified_search.h); 0 = none (the default: the sets'
  /// local solver is SLSQP already; a polish helps derivative-free sets, e.g. --local cobyla).
  /// Used for models with a branch Jacobian (every generated and compiled one). [0, 10000].
  int gradient_polish = 0;
  std::uint64_t seed = 1;  ///< global seed; each candidate's seed is derived from it and its id
  int threads = 0;         ///< 0 = every core (std::thread::hardware_concurrency)
  /// A point whose fastest pole exceeds this (rad/s) is infeasible: with element values at
  /// extreme ratios (e.g. R/I ~ 1e8 s^-1) the branch realisation carries large cancelling
  /// terms and the simulated peaks lose accuracy (measured: 0.006 % at 1e6, 0.3 % at 1e7,
  /// > 20 % at 1e8 rad/s). Must be > 0.
  double max_pole_magnitude = 1e6;
  /// Base optimiser settings; max_evaluations, seed and extra_constraints are set per
  /// candidate. Default: design_optimizer_defaults().
  OptimizerOptions optimizer = design_optimizer_defaults();

  /// Throws OptionError (name, value, allowed range) for any bad entry, including the load
  /// cases' own options.
  void validate() const;
};

/// One optimised (or evaluated) model.
struct CandidateResult {
  std::string id;              ///< "benchmark", "optimised_benchmark", "N12", ...
  std::string expr;            ///< network text, e.g. "R + (I | C)"
  std::string role;            ///< "benchmark", "optimised_benchmark" or "candidate"
  std::string family;          ///< family id from enumeration (may be empty)
  double J = 0.0;              ///< N (peak or RMS F_R over the bump)
  double peak_roll_deg = 0.0;  ///< max |theta| over the fishhook (deg)
  bool feasible = false;       ///< peak roll <= the benchmark's (and the point could be evaluated)
  double constraint_margin_deg = 0.0;           ///< theta_ref - peak roll (>= 0 when feasible)
  double constraint_margin_pct = 0.0;           ///< 100 (theta_ref - peak roll) / theta_ref
  std::vector<std::string> parameters;          ///< names in model order
  std::map<std::string, double> values;         ///< SI values by name
  std::map<std::string, std::string> on_bound;  ///< name -> "lower" / "upper" (only those on one)
  std::map<std::string, double> mechanical;     ///< name -> A^2 R (N s/m), A^2 I (kg), A^2/C (N/m)
  int evaluations = 0;
  bool certified = false;   ///< the independent start sets agree within the tolerance
  double spread_pct = 0.0;  ///< 100 (J_k - J*) / J* of the k-th best independent start set
  int starts = 0;           ///< start sets run (independent ones and the warm set)
  /// Best J of each start set in run order (N; inf for a set without a feasible point); the
  /// warm set, when run, is first (warm_set).
  std::vector<double> start_set_J;
  bool warm_set = false;
  std::vector<std::string> limits;  ///< ids of the simpler candidates this one contains
  /// For an optimum with an element on a bound: the simpler candidate that element's limit
  /// leaves (its id), else empty.
  std::string reduces_to;
  /// The optimum is that simpler candidate's exactly: an element at 0 or inf (values holds 0 or
  /// inf, on_bound "zero" or "infinity"; elements that vanish with it have no value and
  /// on_bound "irrelevant"), which no point inside the bounds beat. Re-simulate it with the
  /// simpler candidate's model (realising_candidate).
  bool at_limit = false;
  /// Not optimised itself: its values realise the optimum of its family's representative (the
  /// candidate whose id is `family`), the same G(s) (docs/DESIGN.md, "Families"); certified and
  /// spread_pct are the representative's. status is then "family_optimum".
  bool family_optimum = false;
  std::string
      status;  ///< OptimizeStatus name, "evaluated" (the benchmark as is) or "family_optimum"
  std::string message;
  double seconds = 0.0;
  std::uint64_t seed = 0;
  std::string config_hash;
  bool reused = false;  ///< taken from runs.jsonl, not recomputed
  /// Filled by the study once the references are known; NaN-free (0 when not applicable).
  double improvement_vs_benchmark_pct = 0.0;
  double improvement_vs_optimised_benchmark_pct = 0.0;

  nlohmann::ordered_json to_json() const;
  /// Throws std::invalid_argument (nlohmann) / OptionError for a malformed line.
  static CandidateResult from_json(const nlohmann::json& j);
};

/// True for the statuses whose point may be used ("converged", "budget_exhausted", "time_limit",
/// "roundoff_limited", "evaluated", "family_optimum").
bool usable_status(const std::string& status);

/// Improvement 100 (J_ref - J) / J_ref, in %.
double improvement_pct(double J_ref, double J);

/// Roll-mode area A = A_u + A_l (docs/MODEL.md §3.3) used for the mechanical equivalents.
double roll_mode_area(const runtime::VehicleParameters& vehicle);
/// A^2 R (N s/m) for R*, A^2 I (kg) for I*, A^2 / C (N/m) for C* and C_A.
std::map<std::string, double> mechanical_equivalents(const runtime::VehicleParameters& vehicle,
                                                     const std::map<std::string, double>& values);

/// The cost and constraint of one bound model point (physical units).
struct PointCost {
  bool ok = false;
  std::string message;  ///< why not ok (unstable, non-finite, invalid model)
  double J = 0.0;
  double force_max = 0.0;  ///< max_t F_R (N)
  double force_min = 0.0;  ///< min_t F_R (N)
  double roll_max = 0.0;   ///< max_t theta (rad)
  double roll_min = 0.0;   ///< min_t theta (rad)
  double peak_roll = 0.0;  ///< max |theta| (rad)
};
/// Not ok when the model is invalid, unstable, not finite, or has a pole faster than
/// max_pole_magnitude (rad/s; infinity disables the check).
PointCost evaluate_point(const runtime::NetworkModel& model,
                         const runtime::VehicleParameters& vehicle,
                         const DesignEvaluator& evaluator, const std::vector<double>& bound,
                         runtime::ChannelWorkspace& workspace, double max_pole_magnitude);

/// A point's cost with its exact gradient with respect to the bound values (d/d bound_j, model
/// parameter order; docs/MODEL.md §10.1). Empty gradients unless cost.ok.
struct PointCostGradient {
  PointCost cost;
  Eigen::VectorXd d_J, d_force_max, d_force_min, d_roll_max, d_roll_min;
};
/// The same as evaluate_point, with the gradient from the model's exact state-space derivatives
/// (runtime::NetworkModel::state_space_with_derivatives) carried through the simulation
/// (DesignEvaluator::evaluate_with_gradient). Not ok, with a message, for a model without a
/// branch Jacobian.
PointCostGradient evaluate_point_with_gradient(const runtime::NetworkModel& model,
                                               const runtime::VehicleParameters& vehicle,
                                               const DesignEvaluator& evaluator,
                                               const std::vector<double>& bound,
                                               runtime::SensitivityWorkspace& workspace,
                                               double max_pole_magnitude);

/// Seed of one candidate: a mix of the global seed and the candidate's id and network text.
std::uint64_t candidate_seed(std::uint64_t global_seed, const std::string& id,
                             const std::string& expr);

/// Config hash of one optimisation (vehicle, load cases, bounds, budget, search settings,
/// seed, optimiser options, role, report id and network, the hashes of the candidates it
/// starts from, result format version), 16 hex digits. `id` empty: model.id().
std::string config_hash(const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const runtime::NetworkModel& model, const std::string& role,
                        const std::string& id = "",
                        const std::vector<std::string>& limit_hashes = {});

/// The result file of a study: one JSON object per line. Reading skips lines that do not parse
/// (a line torn by an interruption); appending writes one line and fsyncs. Thread-safe.
class RunLog {
 public:
  /// Opens (creating) path for appending and reads the lines already there. Throws
  /// OptionError naming the path when it cannot be opened for writing.
  explicit RunLog(const std::string& path);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  const std::string& path() const { return path_; }
  /// A stored result by config hash (the last line with that hash wins).
  std::optional<CandidateResult> find(const std::string& hash) const;
  /// Lines read at start that did not parse.
  int skipped_lines() const { return skipped_; }
  /// Lines of another result format (written by an older hisnet): read, not reused.
  int older_format_lines() const { return older_; }
  void append(const CandidateResult& result);

 private:
  std::string path_;
  int fd_ = -1;
  int skipped_ = 0;
  int older_ = 0;
  std::map<std::string, CandidateResult> stored_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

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
  int reused = 0;        ///< results taken from runs.jsonl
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

/// Runs the study. `benchmark` is NetworkModel::find_builtin("benchmark") (or an equivalent
/// model with parameters R, C_A); `candidates` are the networks to optimise (report ids unique,
/// "benchmark" and "optimised_benchmark" reserved). `log` may be null (no resume). Throws
/// OptionError for bad options (before any optimisation) and ModelError when the benchmark
/// itself cannot be evaluated (unstable or non-finite).
DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<DesignCandidate>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        RunLog* log = nullptr, const ProgressFunction& progress = {});

/// The same for models under their own ids, with optional family marks (one per model).
DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<runtime::NetworkModel>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        RunLog* log = nullptr, const ProgressFunction& progress = {},
                        const std::vector<std::string>& families = {});

/// The candidate whose model and result realise candidate i's optimum: i itself, or, when i's
/// optimum is one of its limits (CandidateResult::at_limit), that limit's (followed through).
std::size_t realising_candidate(const DesignReport& report, std::size_t i);

/// The bound values of a result (model order), for re-simulating it.
std::vector<double> bound_values(const runtime::NetworkModel& model, const CandidateResult& r);

}  // namespace hisnet::optimization
