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

/// Reads a JSON file of at most kMaxInputFileBytes (network/text_file.h); a missing or larger
/// file names it (`what` says which kind, e.g. "vehicle"), invalid JSON is a ParseError with
/// the file, line and column; a key given twice in one object and a number no double holds
/// (1e400) are UserErrors naming the file.
nlohmann::json read_json_file(const std::string& path, const std::string& what);

/// Applies --vehicle and --set (a name given twice is an error); vehicle names are validated
/// here (name, value, range), element values against coupled_value_range (network/element.h),
/// element names later by NetworkModel::bind against the chosen network.
ModelSettings read_model_settings(const std::string& vehicle_file,
                                  const std::vector<std::string>& set_options);

}  // namespace hisnet::cli
