#pragma once
/// \file
/// Shared command-line input handling: a NETWORK argument (series-parallel expression or netlist
/// file), `--set NAME=VALUE,...` bindings and complex numbers such as `0+9.42j`.

#include <complex>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "network/netlist.h"
#include "network/sp_network.h"

namespace hisnet::cli {

struct NetworkInput {
  Netlist netlist;
  std::optional<SpNetwork> expression;  ///< set when NETWORK was an expression
  std::string label;                    ///< the expression text or the file path
};

/// True when a NETWORK argument names a netlist file: an existing file, a path (has '/') or a
/// name ending in .net.
bool names_netlist_file(const std::string& argument);

/// A path to an existing file (or one ending in .net) is read as a netlist; anything else is
/// parsed as a series-parallel expression.
NetworkInput read_network_argument(const std::string& argument);

/// Parses "R=1e8,C=2e-10" (also accepts several --set options joined by ','). Every value must
/// be a finite decimal number and every name appear once; ValueError messages begin with
/// `option` ("--set", "--values").
std::map<std::string, double> parse_assignments(const std::string& text,
                                                const std::string& option = "--set");

/// parse_assignments over the values of a repeated option; a name given in two of them is an
/// error too.
std::map<std::string, double> parse_assignment_list(const std::vector<std::string>& items,
                                                    const std::string& option = "--set");

/// Parses "0+9.42j", "9.42j", "-1.5", "2-3i". Throws ValueError with the text.
std::complex<double> parse_complex(const std::string& text);

/// The text parse_complex reads back to the same value: "0+9.42j", "-1.5-2j" (each part in
/// its shortest round-trip form).
std::string format_complex(std::complex<double> z);

}  // namespace hisnet::cli
