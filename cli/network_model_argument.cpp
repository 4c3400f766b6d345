#include "cli/network_model_argument.h"

#include <filesystem>

#include "cli/network_input.h"
#include "codegen/models/model_compiler.h"

namespace hisnet::cli {

namespace {

bool is_builtin_name(const std::string& argument) {
  if (argument == "benchmark" || argument == "R") return true;
  for (const auto& m : runtime::NetworkModel::builtin()) {
    if (m.id() == argument) return true;
  }
  return false;
}

}  // namespace

NetworkModelArgument model_for_network_argument(const std::string& argument) {
  if (is_builtin_name(argument) || !names_netlist_file(argument)) {
    return {codegen::model_for_text(argument), std::nullopt};
  }
  NetworkInput input = read_network_argument(argument);
  const std::string id = std::filesystem::path(argument).stem().string();
  return {codegen::model_for_netlist(input.netlist, id.empty() ? argument : id),
          std::move(input.netlist)};
}

}  // namespace hisnet::cli
