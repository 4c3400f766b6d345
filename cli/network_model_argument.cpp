#include "cli/network_model_argument.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "cli/model_provider.h"
#include "cli/network_input.h"
#include "network/element.h"
#include "network/errors.h"
#include "runtime/models/builtin_models.h"

namespace hisnet::cli {

namespace {

bool is_builtin_name(const std::string& argument) {
  if (argument == "benchmark" || argument == "R") return true;
  return runtime::BuiltinModels::instance().by_id(argument).has_value();
}

}  // namespace

bool looks_like_builtin_id(const std::string& argument) {
  if (argument.size() < 2 || argument[0] != 'N') return false;
  return std::all_of(argument.begin() + 1, argument.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

void check_builtin_id(const std::string& argument, const std::string& option) {
  if (!looks_like_builtin_id(argument) || is_builtin_name(argument)) return;
  const auto& candidates = runtime::BuiltinModels::instance().candidates();
  const std::string range = candidates.empty()
                                ? std::string("none")
                                : candidates.front().id() + ".." + candidates.back().id();
  throw ValueError(option + " " + argument + ": unknown built-in id; the built-in ids are " +
                   range +
                   " and benchmark (or give an expression such as 'C | (R + I)' or a "
                   "netlist file)");
}

NetworkModelArgument model_for_network_argument(const std::string& argument) {
  check_builtin_id(argument, "--network");
  if (is_builtin_name(argument) || !names_netlist_file(argument)) {
    return {runtime::model_for_text(model_provider(), argument), std::nullopt};
  }
  NetworkInput input = read_network_argument(argument);
  const std::string id = std::filesystem::path(argument).stem().string();
  return {model_provider().model(input.netlist, id.empty() ? argument : id),
          std::move(input.netlist)};
}

void check_netlist_values(const Netlist& netlist, const std::map<std::string, double>& overrides) {
  for (const NetlistElement& e : netlist.elements()) {
    if (!e.value || overrides.count(e.parameter)) continue;
    try {
      check_coupled_value(e.name, e.kind, *e.value);
    } catch (const ValueError& err) {
      throw ParseError(netlist.source(), e.line, e.value_column, err.what());
    }
  }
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
