#pragma once
/// \file
/// `hisnet pareto`: the ride-roll Pareto fronts of a design study (docs/DESIGN.md, "Pareto
/// fronts"; study/pareto_study.h). The candidates, vehicle, bounds, load cases and search are
/// design's flags; the network-level study runs first (resuming from OUT/runs.jsonl), then the
/// front of the optimised benchmark and of each candidate (or the best --top K) is swept over
/// the roll limits (resuming from OUT/fronts.jsonl), and the envelope, the Pareto-optimal
/// networks, the CSV, the JSON, report.md and one gnuplot figure are written to OUT.

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// `hisnet pareto [design's candidate, load-case and search flags] [--points N]
/// [--roll-range LO:HI] [--point-evaluations N] [--top K] [--out DIR] [--only ID,...]
/// [--fresh] [--json] [--no-plots]`.
void add_pareto_command(CLI::App& app);

}  // namespace hisnet::cli
