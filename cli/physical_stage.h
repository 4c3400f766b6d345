#pragma once
/// \file
/// The physical-realisation stage (study/physical_study.h) as the CLI runs it: for
/// `hisnet realise` on one network, and as the optional last stage of `hisnet design
/// --physical` on the network stage's best candidate. Both validate their request (every
/// option of this stage) before any long work; this file only runs it and writes its plots.

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "physical/physical_parameters.h"
#include "physical/plot.h"
#include "runtime/vehicle/parameters.h"
#include "study/physical_study.h"

namespace hisnet::cli {

struct PhysicalStageRequest {
  std::string network;                          ///< series-parallel expression, e.g. "C | (R + I)"
  std::map<std::string, double> linear_values;  ///< element values and C_A of the linear optimum
  runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  physical::PhysicalParameters params;  ///< physical defaults (docs/MODEL.md §6.3)
  study::PhysicalStageOptions options;  ///< budget (evaluations per optimisation), seed, ...
  std::filesystem::path out_dir;        ///< plots (and physical.json) go here; empty: none
  /// The physical study's result store (its optimisations are reused from it on a rerun);
  /// empty: none.
  std::filesystem::path store_path;
  bool quiet = false;  ///< no progress lines (design --json)
};

/// The stage's progress on stderr, as the network stage shows its own: one line rewritten on a
/// terminal, a plain line every 10 s otherwise; nothing when quiet.
class PhysicalProgressPrinter {
 public:
  PhysicalProgressPrinter(bool terminal, bool quiet);
  ~PhysicalProgressPrinter();
  PhysicalProgressPrinter(const PhysicalProgressPrinter&) = delete;
  PhysicalProgressPrinter& operator=(const PhysicalProgressPrinter&) = delete;
  void update(const study::PhysicalProgress& progress);

 private:
  using Clock = std::chrono::steady_clock;
  bool terminal_, quiet_;
  bool printed_ = false;
  Clock::time_point last_ = Clock::now();
};

/// The store of the physical study's results in an output folder: DIR/physical_runs.jsonl.
std::filesystem::path physical_store_path(const std::filesystem::path& out_dir);

/// The stage's options for `budget` evaluations per optimisation and `seed` (the rest default).
study::PhysicalStageOptions physical_stage_options(int budget, std::uint64_t seed);

/// --allow-cavitation and --allow-lift-off (docs/MODEL.md §9.2): what may happen in a feasible
/// physical design; --coil-diameter (§9.1): how an inertance is realised.
void add_physical_stage_flags(CLI::App* cmd, study::PhysicalStageOptions& options);

/// The plots' entry of the report: [{csv, script, rendered, png, svg | error}, ...].
nlohmann::json plots_json(const std::vector<physical::PlotFiles>& plots);

/// Runs the physical stage for `hisnet design --physical` and returns its report JSON (the
/// "physical" entry of report.json: {"benchmark", "optimised_benchmark", "realised", ...}),
/// with the plot files listed under "plots". Writes the plots (gnuplot PNG + SVG + CSV) into
/// request.out_dir; reuses and appends to request.store_path. Throws
/// runtime::ParameterError/OptionError for bad input and physical::SolverError when the physical
/// benchmark cannot be simulated.
nlohmann::json run_physical_stage_for_design(const PhysicalStageRequest& request);

}  // namespace hisnet::cli
