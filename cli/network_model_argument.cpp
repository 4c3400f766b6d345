#include "cli/network_model_argument.h"

#include <CLI/CLI.hpp>

#include <filesystem>

#include "cli/model_provider.h"
#include "cli/network_input.h"
#include "runtime/models/builtin_models.h"

namespace hisnet::cli {

namespace {

bool is_builtin_name(const std::string& argument) {
  if (argument == "benchmark" || argument == "R") return true;
  return runtime::BuiltinModels::instance().by_id(argument).has_value();
}

}  // namespace

NetworkModelArgument model_for_network_argument(const std::string& argument) {
  if (is_builtin_name(argument) || !names_netlist_file(argument)) {
    return {runtime::model_for_text(model_provider(), argument), std::nullopt};
  }
  NetworkInput input = read_network_argument(argument);
  const std::string id = std::filesystem::path(argument).stem().string();
  return {model_provider().model(input.netlist, id.empty() ? argument : id),
          std::move(input.netlist)};
}

void add_model_options(CLI::App& command, std::string& network, std::vector<std::string>& set,
                       std::string& vehicle) {
  command
      .add_option("--network", network,
                  "network at the accumulator inlet: R (benchmark), an id such as N12, an "
                  "expression such as 'C | (R + I)', or a netlist file FILE.net with one port "
                  "(any two-terminal network; its values are defaults for --set)")
      ->capture_default_str();
  command.add_option("--set", set, "values NAME=VALUE,...: vehicle parameters or element values");
  command.add_option("--vehicle", vehicle, "JSON file overriding vehicle/HIS parameters");
}

}  // namespace hisnet::cli
