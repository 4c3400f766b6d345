#pragma once
/// \file
/// Multi-port hydraulic networks from netlist text, one statement per line, `#` comments:
///
///     R1 a n 2.5e8      # element: name, node, node, optional value (SI units)
///     C1 n 0            # value omitted: a free symbolic parameter named after the element
///     R_Bu b m R_u      # value given as a name: the element uses the shared parameter R_u
///     port A1 a         # a port between node a and the reference node
///     port P a b        # a port between nodes a and b (pressure of a relative to b)
///
/// Node `0` (or `gnd`) is the reference. Sign convention (docs/MODEL.md §3.1): a port's flow is
/// positive into the network at its first node and out at its second, and its pressure is the
/// first node's pressure minus the second's, so that P = Z(s) Q.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "network/element.h"
#include "network/sp_network.h"

namespace hisnet {

struct NetlistElement {
  std::string name;
  ElementKind kind{};
  std::string node_a, node_b;
  std::string parameter;        ///< symbol name: the element name unless shared
  std::optional<double> value;  ///< bound value in SI units, if given
  int line = 0, column = 0;
  int value_column = 0;  ///< column of the value's token (0: no value token)
};

struct NetlistPort {
  std::string name;
  std::string node_pos, node_neg;  ///< node_neg is "0" for a grounded port
  int line = 0, column = 0;
};

/// The reference node's canonical name.
inline constexpr std::string_view kReferenceNode = "0";

class Netlist {
 public:
  Netlist() = default;

  /// Parses and validates netlist text; ParseError (file:line:column) or TopologyError.
  static Netlist parse(std::string_view text, const std::string& source = "<netlist>");
  /// Reads a file and parses it; Error when the file cannot be read.
  static Netlist read_file(const std::string& path);
  /// The two-terminal network of a series-parallel expression: one port `P` from node `p` to
  /// the reference.
  static Netlist from_sp_network(const SpNetwork& network);

  const std::string& source() const { return source_; }
  const std::vector<NetlistElement>& elements() const { return elements_; }
  const std::vector<NetlistPort>& ports() const { return ports_; }
  std::vector<std::string> port_names() const;
  /// Non-reference nodes in natural order.
  std::vector<std::string> nodes() const;
  /// Parameter names (symbols) in canonical order (kind R < I < C, then natural name).
  std::vector<std::string> parameter_names() const;
  /// Kind of a parameter; throws ValueError if there is no such parameter.
  ElementKind parameter_kind(const std::string& parameter) const;
  /// Values bound in the text, by parameter name.
  std::vector<std::pair<std::string, double>> bound_values() const;
  const NetlistElement* find_element(std::string_view name) const;

  /// Canonical netlist text (sorted by line order, normalised spacing).
  std::string to_text() const;

  /// Builders used by placement and tests; call validate() when done.
  void add_element(NetlistElement element);
  void add_port(NetlistPort port);
  void remove_element(std::string_view name);
  /// Checks the rules listed in netlist.cpp; throws TopologyError / SingularNetworkError.
  void validate() const;

 private:
  std::string source_ = "<netlist>";
  std::vector<NetlistElement> elements_;
  std::vector<NetlistPort> ports_;
};

/// Validates a value bound to an element: finite and > 0. Throws ValueError naming the element.
void check_element_value(const std::string& element, ElementKind kind, double value);

}  // namespace hisnet
