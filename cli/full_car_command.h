#pragma once
/// \file
/// `hisnet full-car`: one network at the accumulator branches of the 7-DOF full car
/// (docs/MODEL.md §2.1, §3.8), in the cross-axle and the per-axle layouts: each layout's state
/// size, stability and static roll, pitch and warp stiffness, side by side.

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// `hisnet full-car [--network NET] [--set NAME=VALUE,...] [--vehicle FILE]
/// [--layout both|cross-axle|per-axle] [--json]`. The vehicle file is the half-car's: it becomes
/// the full car's front axle (runtime::FullCarParameters::with_front_axle).
void add_full_car_command(CLI::App& app);

}  // namespace hisnet::cli
