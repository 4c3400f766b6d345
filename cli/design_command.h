#pragma once
/// \file
/// `hisnet design`: the network-level case study (docs/MODEL.md §5, §7). With no arguments: the
/// benchmark, the optimised benchmark and every candidate of R=1,I=1,C=1 (N1..N17), each with
/// its element values and C_A optimised for the bump cost under the fishhook roll constraint.
/// Writes report.json, report.md, runs.jsonl (resumable), CSV time histories and gnuplot plots.

#include <CLI/CLI.hpp>
#include <string>

#include "runtime/cost_evaluator.h"
#include "runtime/load_cases/rough_road.h"

namespace hisnet::cli {

/// `hisnet design [--elements SPEC] [--host NETLIST --replace E1,E2] [--vehicle FILE]
/// [--set NAME=VALUE,...] [--bound NAME=LO:HI,...] [load-case options] [--cost peak|rms]
/// [--threads N] [--seed N] [--budget N] [--out DIR] [--only ID,...] [--fresh] [--json]
/// [--no-plots]`.
void add_design_command(CLI::App& app);

/// The load-case options shared by `design` and `simulate` (bump, fishhook, step).
struct LoadCaseFlags {
  runtime::CostOptions cost;
  std::string wheel = "right";
  std::string norm = "peak";
};
void add_load_case_options(CLI::App* cmd, LoadCaseFlags& flags);
/// Applies the string flags (wheel, norm) and validates every load-case option; errors name
/// the command-line flag (e.g. "--bump-height = 0.7 is out of range (0, 0.5] (m)").
runtime::CostOptions load_case_options(const LoadCaseFlags& flags);

/// Rewrites a core message that names an option field ("bump.height = ...") to name the
/// command-line flag instead ("--bump-height = ...").
std::string with_flag_names(const std::string& message);

}  // namespace hisnet::cli
