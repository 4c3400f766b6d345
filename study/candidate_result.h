#pragma once
/// \file
/// The result of one optimised (or evaluated) model of a network-level study: what the report,
/// the ranking and the result store (result_store.h) hold, and its JSON schema.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"
#include "study/design_record.h"

namespace hisnet::study {

/// Version of the result schema and of what a config hash covers; a line of another format in a
/// result store is read but never reused. 4: candidate seeds from the structural signature; 5: the
/// design record's core (design_record.h: "network" for "expr", units).
inline constexpr const char* kDesignResultFormat = "hisnet-design-result-5";

/// A full-car design's other constraint figures (docs/MODEL.md §5.8).
struct FullCarFigures {
  double peak_pitch_deg = 0.0;  ///< max |phi| over braking, deg (inf: not evaluated)
  double warp = 0.0;            ///< static warp stiffness, N/m (inf: not evaluated)
};

/// One optimised (or evaluated) model: the design record's core (design_record.h; `network` is
/// the network text, e.g. "R + (I | C)"; role "benchmark", "optimised_benchmark" or "candidate")
/// and what the network-level search adds.
struct CandidateResult : DesignRecord {
  std::string family;                        ///< family id from enumeration (may be empty)
  double constraint_margin_deg = 0.0;        ///< theta_ref - peak roll (>= 0 when feasible)
  double constraint_margin_pct = 0.0;        ///< 100 (theta_ref - peak roll) / theta_ref
  std::map<std::string, double> mechanical;  ///< name -> A^2 R (N s/m), A^2 I (kg), A^2/C (N/m)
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
  /// CPU time of the thread that computed this result, s, over the whole job (set-up, search,
  /// the final evaluation; `seconds` is the search's wall time, which also counts a paused job
  /// or a loaded machine). < 0: not measured (records written before the field existed, which
  /// stay readable).
  double cpu_seconds = -1.0;
  /// The full car's study only: peak pitch and warp stiffness ("full_car" in the JSON).
  std::optional<FullCarFigures> full_car;
  bool reused = false;  ///< taken from the result store, not recomputed
  /// The core (with each element's unit) and then the fields above, with "format" first.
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
/// The same for a candidate of `model`. A port model's candidate sits in a pipeline, where an
/// element's flow is no single strut velocity times one area (a valve at an upper chamber sees
/// A_u, one inside a bridge a mix): its elements get no equivalent, only C_A (the accumulator,
/// which the roll-mode flow fills) keeps one.
std::map<std::string, double> mechanical_equivalents(const runtime::VehicleParameters& vehicle,
                                                     const std::map<std::string, double>& values,
                                                     const runtime::NetworkModel& model);

/// The bound values of a result (model order), for re-simulating it. Throws ModelError naming
/// the parameter the result has no value for.
std::vector<double> bound_values(const runtime::NetworkModel& model, const CandidateResult& r);

}  // namespace hisnet::study
