#pragma once
/// \file
/// Vehicle and model parameters from the command line: `--vehicle FILE` (JSON overriding any
/// subset of specs/parameters.json) and `--set NAME=VALUE,...` (vehicle parameters by their
/// docs/MODEL.md names, or the network's element values such as R, I, C; C_A is both).

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/vehicle/parameters.h"

namespace hisnet::cli {

struct ModelSettings {
  runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  std::map<std::string, double> element_values;  ///< names that are not vehicle parameters
};

/// Reads a JSON file; a missing file names it (`what` says which kind, e.g. "vehicle"), invalid
/// JSON is a ParseError with the file, line and column.
nlohmann::json read_json_file(const std::string& path, const std::string& what);

/// Applies --vehicle and --set; vehicle names are validated here (name, value, range), element
/// names later by NetworkModel::bind against the chosen network.
ModelSettings read_model_settings(const std::string& vehicle_file,
                                  const std::vector<std::string>& set_options);

}  // namespace hisnet::cli
