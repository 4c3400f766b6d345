#pragma once
/// \file
/// The flags `hisnet design` shares with the commands built on a design study (`hisnet pareto`):
/// the candidates and their placement, the vehicle, the search bounds, the load cases and the
/// search settings, parsed into a DesignRequest (design_request.h).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/design_request.h"
#include "cli/load_case_flags.h"
#include "runtime/load_cases/full_car_load_cases.h"

namespace hisnet::cli {

/// The flags that are text to be parsed into the request; every other flag is bound to its
/// field of the request directly.
struct DesignFlags {
  std::string vehicle;
  std::vector<std::string> set;
  std::vector<std::string> bound;
  LoadCaseFlags load;
  std::string local = "slsqp";
  std::string out = "hisnet-out";
  bool no_plots = false;
  /// --vehicle-model and the full car's flags (design only; add_vehicle_model_options).
  std::string vehicle_model = "half-car";
  std::string layout = "cross-axle";
  std::string bump_corner = "FR";
  runtime::BrakingOptions braking;
  double warp_limit = 1.0;
  const CLI::App* command = nullptr;  ///< to tell the full car's flags given from defaults
  /// --objective and its road's flags (design only; add_objective_options).
  std::string objective = "J";
  std::string road_class = "C";
  const CLI::Option* objective_flag = nullptr;
};

struct DesignCommand {
  DesignFlags flags;
  DesignRequest request;
};

/// The parsed flags into the request (the directly bound ones are there already).
DesignRequest request_from_flags(const DesignCommand& c);
/// --network, --elements, --host, --replace, --no-mirror, --values-per-site, --port-model,
/// --vehicle, --set, --bound.
void add_candidate_options(CLI::App* cmd, DesignCommand& c);
/// --threads, --seed, --budget, --bound-benchmark, the certificate's and the local solver's.
void add_search_options(CLI::App* cmd, DesignCommand& c);
/// --vehicle-model half-car|full-car and the full car's --layout, --bump-corner,
/// --braking-deceleration and --warp-limit (docs/MODEL.md §5.8).
void add_vehicle_model_options(CLI::App* cmd, DesignCommand& c);
/// --objective OUTPUT|road:OUTPUT, --road-class, --road-speed: what J measures (cli/
/// ride_objective.h). Needs add_load_case_options' --cost first.
void add_objective_options(CLI::App* cmd, DesignCommand& c);

}  // namespace hisnet::cli
