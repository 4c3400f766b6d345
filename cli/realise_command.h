#pragma once
/// \file
/// `hisnet realise CANDIDATE [--values R=...,I=...,C=...,C_A=...] [--out DIR] [--budget N]
/// [--json]`: the physical-realisation stage (study/physical_study.h) for one network, and
/// the entry point `hisnet design --physical` calls with the network stage's optimum.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "physical/physical_parameters.h"
#include "runtime/parameters.h"

namespace hisnet::cli {

void add_realise_command(CLI::App& app);

struct PhysicalStageRequest {
  std::string network;                          ///< series-parallel expression, e.g. "C | (R + I)"
  std::map<std::string, double> linear_values;  ///< element values and C_A of the linear optimum
  runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  physical::PhysicalParameters params;  ///< physical defaults (docs/MODEL.md §6.3)
  std::filesystem::path out_dir;        ///< plots (and physical.json) go here; empty: none
  int budget = 1500;                    ///< cost evaluations per physical optimisation
  std::uint64_t seed = 1;
};

/// Runs the physical stage for `hisnet design --physical` and returns its report JSON (the
/// "physical" entry of report.json: {"benchmark", "optimised_benchmark", "realised", ...}),
/// with the plot files listed under "plots". Writes the plots (gnuplot PNG + SVG + CSV) into
/// request.out_dir. Throws runtime::ParameterError/OptionError for bad input and
/// physical::SolverError when the physical benchmark cannot be simulated.
nlohmann::json run_physical_stage_for_design(const PhysicalStageRequest& request);

}  // namespace hisnet::cli
