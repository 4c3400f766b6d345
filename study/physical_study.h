#pragma once
/// \file
/// The physical-realisation stage (the paper's "Physical device realisation"; docs/MODEL.md §4, §5,
/// §9), in four steps:
///   1. physical benchmark: the network benchmark's R_u, R_l, R_a become orifices by the
///      least-squares fit (orifice_fit.h), C_A the accumulator of docs/MODEL.md §6.3;
///   2. optimised physical benchmark: its accumulator branch (d_a, V_acc, p_pre) re-optimised;
///   3. realised design: the chosen network's elements become parts (realisation.h), started
///      at the linear optimum and optimised (part sizes, V_acc, p_pre);
///   both optimisations minimise J = peak |F_R| over the bump subject to peak |θ| over the
///   fishhook <= the *physical benchmark's* and the parts' limits (device travel, stroke,
///   accumulator bottom-out); they are independent and run on two threads;
///   4. assessment of the three designs: suspension travel and tyre force over the bump and the
///      fishhook, body acceleration and tyre force on an ISO 8608 rough road.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "network/sp_network.h"
#include "physical/orifice_fit.h"
#include "physical/physical_cost.h"
#include "physical/plot.h"
#include "physical/realisation.h"
#include "physical/simulation.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/vehicle/parameters.h"
#include "study/result_store.h"

namespace hisnet::study {

struct PhysicalStageOptions {
  physical::PhysicalCostOptions cost;
  physical::RealisationRules rules;
  runtime::RoughRoadOptions rough_road;
  int budget = 1500;           ///< cost evaluations per optimisation (>= 10)
  double max_seconds = 240.0;  ///< wall-clock limit per optimisation (> 0)
  std::uint64_t seed = 1;
  bool parallel = true;    ///< the two optimisations on two threads
  int fit_iterations = 6;  ///< physical bump runs of the benchmark sizing
  bool assess = true;      ///< run the bump/fishhook/rough-road assessment

  /// Every field (config hashes leave out `parallel`, `assess` and `rough_road`, which do not
  /// change the optimised designs).
  nlohmann::ordered_json to_json() const;
  void validate() const;  ///< throws runtime::OptionError
};

/// One of the three designs.
struct StageDesign {
  std::string label;  ///< "physical benchmark", "optimised physical benchmark", "realised"
  /// The design record's id and role (design_record.h): "physical_benchmark" / "benchmark",
  /// "optimised_physical_benchmark" / "optimised_benchmark", "realised" / "realised",
  /// "realised_start" / "start".
  std::string id, role;
  std::string config_hash;  ///< the optimisation's job hash (optimised designs only)
  std::string network;      ///< the accumulator-branch network (text)
  physical::PhysicalDesign design;
  physical::PhysicalCostResult cost;
  bool feasible = false;        ///< roll and part limits hold (the benchmark: by definition)
  nlohmann::json optimisation;  ///< status, evaluations, seconds, bounds hit (optimised only)
  std::vector<std::string> adjustments;  ///< realisation start values moved onto bounds
};

struct AssessmentRun {
  std::string design;
  std::string excitation;
  physical::RunResult run;
  std::vector<std::string> flags;
};

struct PhysicalStageReport {
  physical::PhysicalParameters params;  ///< sized fixed parameters (valves) shared by all designs
  physical::BenchmarkSizing sizing;
  StageDesign benchmark, optimised_benchmark, realised;
  StageDesign realised_start;  ///< the realisation at the linear optimum, before optimising
  std::map<std::string, double> linear_values;  ///< the linear optimum it started from
  double improvement_pct = 0.0;                 ///< 100 (J_optbench − J_realised)/J_optbench
  /// The gain's solver uncertainty (issue 15): the optimised benchmark and the realised design
  /// evaluated again at rtol / 100; 100 (|ΔJ_optbench| + |ΔJ_realised|) / J_optbench (inf when
  /// either cannot be evaluated there, or either design was not evaluated).
  double improvement_uncertainty_pct = HUGE_VAL;
  /// improvement_pct > improvement_uncertainty_pct and both designs feasible: the realised
  /// design is better than the optimised physical benchmark by more than the solver can tell.
  bool improvement_established = false;
  double tight_rtol = 0.0;  ///< the rtol of that second evaluation
  double J_tight_optimised_benchmark = HUGE_VAL, J_tight_realised = HUGE_VAL;  ///< N
  int threads = 1;  ///< threads the two optimisations ran on (PhysicalStageOptions::parallel)
  /// Whether cavitation and lift-off were allowed in a feasible design (PhysicalCostOptions).
  physical::LimitPolicy policy;
  std::vector<AssessmentRun> assessment;
  double seconds = 0.0;
  double seconds_sizing = 0.0, seconds_optimisation = 0.0, seconds_assessment = 0.0;

  /// {"benchmark", "optimised_benchmark", "realised" (with "start", the realisation at the
  ///  linear optimum): each a design record (design_record.h: the core, then "flags", "limits",
  ///  "optimisation", ...), "orifice_fit", "assessment", "fixed_parameters", "timing"}.
  nlohmann::json to_json() const;
  /// The results table as text (design, J, % vs optimised benchmark, peak roll, parameters),
  /// ending with improvement_sentence().
  std::string table() const;
  /// "realised vs optimised physical benchmark: +0.091 % in J, solver uncertainty 0.250 % (the
  /// same designs at rtol 1e-06): not an improvement beyond the solver's uncertainty".
  std::string improvement_sentence() const;
};

/// How far the stage's two optimisations are: cost evaluations done over both, their budget
/// (2 x PhysicalStageOptions::budget; an optimisation may stop earlier), wall seconds since
/// they started. Called from the optimisation threads, one call at a time per evaluation.
struct PhysicalProgress {
  long evaluations = 0;
  long budget = 0;
  double seconds = 0.0;
};
using PhysicalProgressCallback = std::function<void(const PhysicalProgress&)>;

/// Runs steps 1–4 for `network` with the linear optimum `linear_values` (its element values
/// and "C_A"). Throws runtime::ParameterError/OptionError for bad input and SolverError when
/// the physical benchmark itself cannot be simulated; failures of optimisation candidates are
/// counted by the optimiser and reported.
PhysicalStageReport run_physical_stage(const runtime::VehicleParameters& vehicle,
                                       const physical::PhysicalParameters& params,
                                       const SpNetwork& network,
                                       const std::map<std::string, double>& linear_values,
                                       const PhysicalStageOptions& options = {},
                                       ResultStore* store = nullptr,
                                       const PhysicalProgressCallback& progress = {});

/// Schema version of the physical study's result records.
inline constexpr const char* kPhysicalResultFormat = "hisnet-physical-result-1";

/// Writes the figures into dir: the three orifice fits, the cost responses (F_R over the bump,
/// θ over the fishhook), and the assessment (bump, fishhook, rough road), each as CSV + gnuplot
/// script + PNG + SVG.
std::vector<physical::PlotFiles> write_stage_plots(const PhysicalStageReport& report,
                                                   const std::filesystem::path& dir);

}  // namespace hisnet::study
