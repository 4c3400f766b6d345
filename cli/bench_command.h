#pragma once
#include <CLI/CLI.hpp>

namespace hisnet::cli {
/// `hisnet bench [--json] [--quick] [--repeat N]`: the project's benchmark figures, medians of
/// repeated runs on this machine (recorded in docs/BENCHMARKS.md).
void add_bench_command(CLI::App& app);
}  // namespace hisnet::cli
