#pragma once
/// \file
/// `hisnet simulate`: one time response of one network at given values, with the peak and RMS
/// of every half-car output (docs/MODEL.md §2: z_s theta zdd_s Delta_L Delta_R F_L F_R F_tL F_tR).

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// `hisnet simulate --network EXPR [--set NAME=VALUE,...] [--vehicle FILE]
/// --scenario bump|fishhook|road [load-case and road options] [--json] [--csv FILE]`.
void add_simulate_command(CLI::App& app);

}  // namespace hisnet::cli
