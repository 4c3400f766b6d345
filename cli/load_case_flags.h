#pragma once
/// \file
/// The load-case options shared by `design` and `simulate` (bump, fishhook, step; design also
/// the cost norm), bound to the fields of runtime::CostOptions.

#include <CLI/CLI.hpp>
#include <string>

#include "cli/option_names.h"
#include "runtime/vehicle/cost_evaluator.h"

namespace hisnet::cli {

struct LoadCaseFlags {
  runtime::CostOptions cost;
  std::string wheel = "right";
  std::string norm = "peak";
};

/// Whether the command has a cost J (design: --cost peak|rms) or only simulates (simulate).
enum class CostNormFlag { kWith, kWithout };

/// Adds the load-case options to `cmd`, each recording its field in `names`.
void add_load_case_options(CLI::App* cmd, LoadCaseFlags& flags, OptionNames& names,
                           CostNormFlag norm = CostNormFlag::kWith);

/// The options the flags give (the string flags wheel and norm applied). Not validated: the
/// caller checks them with `names.check([&] { options.validate(); })`, so that errors name the
/// flag (e.g. "--bump-height: 0.7 is out of range (0, 0.5] (m)").
runtime::CostOptions load_case_options(const LoadCaseFlags& flags);

}  // namespace hisnet::cli
