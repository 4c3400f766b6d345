#pragma once
/// \file
/// The model for a `--network` argument of `hisnet tf` and `hisnet simulate`: "R" or
/// "benchmark", a checked-in id ("N12"), a series-parallel expression, or a netlist file with
/// one port (any two-terminal network, bridges included) in place of the accumulator-inlet
/// resistance (docs/MODEL.md §3.2).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "network/netlist.h"
#include "runtime/models/network_model.h"

namespace CLI {
class App;
}

namespace hisnet::cli {

struct NetworkModelArgument {
  runtime::NetworkModel model;
  std::optional<Netlist> netlist;  ///< set when the argument was a netlist file
};

/// Names of the built-in models win over files of the same name; then a netlist file
/// (read_network_argument's rule: an existing file, a path, or a name ending in .net) is read
/// and its model taken from cli::model_provider() (id: the file name without directory and
/// .net); anything else goes to runtime::model_for_text over the same provider.
NetworkModelArgument model_for_network_argument(const std::string& argument);

/// Checks every value a netlist file binds, unless `overrides` (--set's element values, by
/// parameter name) replaces it, against coupled_value_range (network/element.h, docs/MODEL.md
/// §4.1): the vehicle-model commands (tf, ss, simulate) couple it to the vehicle. Throws
/// ParseError "FILE:LINE:COLUMN: R1 = 1e-300 is out of range [10, 1e+15] (Pa s/m^3) ..." at
/// the value's token. `hisnet impedance` does not call it: its evaluation is symbolic and takes
/// any positive value.
void check_netlist_values(const Netlist& netlist, const std::map<std::string, double>& overrides);

/// True for an argument shaped like a built-in id: 'N' and digits ("N12", "N99").
bool looks_like_builtin_id(const std::string& argument);

/// Throws ValueError "<option> N99: unknown built-in id; the built-in ids are N1..N17 ..." for
/// an argument shaped like a built-in id that is none (instead of the parser's "unknown
/// element kind 'N'").
void check_builtin_id(const std::string& argument, const std::string& option);

/// The options of every command that binds one model (tf, ss, simulate): `--network` (default
/// kept from `network`), `--set NAME=VALUE,...` and `--vehicle FILE`.
void add_model_options(CLI::App& command, std::string& network, std::vector<std::string>& set,
                       std::string& vehicle);

}  // namespace hisnet::cli
