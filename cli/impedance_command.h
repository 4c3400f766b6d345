#pragma once
#include <CLI/CLI.hpp>

namespace hisnet::cli {
/// `hisnet impedance NETWORK [--set NAME=VALUE,...] [--eval S] [--json] [--latex]`.
void add_impedance_command(CLI::App& app);
/// `hisnet demo`: the benchmark pipeline's Z(s) (docs/MODEL.md §3.2), closed form and at 1.5 Hz.
void add_demo_command(CLI::App& app);
}  // namespace hisnet::cli
