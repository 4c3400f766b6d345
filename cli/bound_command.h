#pragma once
/// \file
/// `hisnet bound --degree n`: the passive bound (docs/DESIGN.md, "The passive bound";
/// study/passive_bound.h). The network-level study runs first with design's flags (resuming from
/// OUT/runs.jsonl); then the cost is optimised over every passive Z_N of degree <= n, started
/// from the study's networks, and compared with the best of them of at most n reactive
/// elements. Writes bound.json, report.md, bode.csv and bound.gp (PNG/SVG by gnuplot) to OUT.

#include <CLI/CLI.hpp>

namespace hisnet::cli {

void add_bound_command(CLI::App& app);

}  // namespace hisnet::cli
