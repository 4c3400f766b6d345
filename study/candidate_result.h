#pragma once
/// \file
/// The result of one optimised (or evaluated) model of a network-level study: what the report,
/// the ranking and the result store (result_store.h) hold, and its JSON schema.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::study {

/// Version of the result schema and of what a config hash covers; a line of another format in a
/// result store is read but never reused. 4: candidate seeds from the structural signature.
inline constexpr const char* kDesignResultFormat = "hisnet-design-result-4";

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
  bool reused = false;  ///< taken from the result store, not recomputed
  /// Filled by the study once the references are known; NaN-free (0 when not applicable).
  double improvement_vs_benchmark_pct = 0.0;
  double improvement_vs_optimised_benchmark_pct = 0.0;

  nlohmann::ordered_json to_json() const;
  /// Throws std::invalid_argument (nlohmann) / OptionError for a malformed record or one of
  /// another format.
  static CandidateResult from_json(const nlohmann::json& j);
};

/// True for the statuses whose point may be used ("converged", "budget_exhausted", "time_limit",
/// "roundoff_limited", "evaluated", "family_optimum").
bool usable_status(const std::string& status);

/// Improvement 100 (J_ref - J) / J_ref, in %.
double improvement_pct(double J_ref, double J);

/// Roll-mode area A = A_u + A_l (docs/MODEL.md §3.3) used for the mechanical equivalents.
double roll_mode_area(const runtime::VehicleParameters& vehicle);
/// A^2 R (N s/m) for a resistance, A^2 I (kg) for an inertance, A^2 / C (N/m) for a compliance
/// and C_A (docs/MODEL.md §3.6); names of no kind are left out.
std::map<std::string, double> mechanical_equivalents(const runtime::VehicleParameters& vehicle,
                                                     const std::map<std::string, double>& values);

/// The bound values of a result (model order), for re-simulating it. Throws ModelError naming
/// the parameter the result has no value for.
std::vector<double> bound_values(const runtime::NetworkModel& model, const CandidateResult& r);

}  // namespace hisnet::study
