#pragma once
/// \file
/// `hisnet realise` as a value: the network to realise, the values to start from (or a linear
/// optimisation first), the vehicle, the physical parameters and the stage's options, the
/// outputs. Built from the flags (realise_command.cpp) and validated entirely before any long
/// work; errors name the option ("--budget: 3 is out of range [10, 1e7] (evaluations)").

#include <filesystem>
#include <map>
#include <string>

#include "cli/model_settings.h"
#include "cli/option_names.h"
#include "network/sp_network.h"
#include "physical/physical_parameters.h"
#include "study/physical_study.h"

namespace hisnet::cli {

struct RealiseRequest {
  std::string candidate;  ///< as given: an id (N1..N17, "benchmark") or an expression
  std::string network;    ///< the series-parallel expression it stands for (resolve())
  bool builtin = false;   ///< the candidate is a checked-in model
  /// Element values (and C_A) to start from: --set's element values, then --values. Empty:
  /// optimise the linear network first (linear_budget evaluations).
  std::map<std::string, double> values;
  int linear_budget = 3000;
  ModelSettings settings;  ///< the vehicle (--vehicle, --set)
  physical::PhysicalParameters params;
  study::PhysicalStageOptions options;  ///< budget, seed, parallel
  std::filesystem::path out;            ///< plots and physical.json; empty: none
  bool json = false;
  OptionNames names;

  /// Sets `network` and `builtin` from `candidate` (parse errors name CANDIDATE).
  void resolve();
  /// The network's elements lack values: a linear optimisation gives them.
  bool needs_linear_start() const;
  /// Checks every option and their combinations; throws a UserError naming the option.
  void validate() const;
};

}  // namespace hisnet::cli
