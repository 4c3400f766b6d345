#include "network/netlist.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "network/errors.h"
#include "network/node_union.h"
#include "network/text_file.h"

namespace hisnet {

namespace {

std::string canonical_node(std::string_view name) {
  if (name == "gnd" || name == "GND" || name == "0") return std::string(kReferenceNode);
  return std::string(name);
}

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

bool is_node_name(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

struct Token {
  std::string text;
  int column;
};

std::vector<Token> tokenize(const std::string& line) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < line.size()) {
    if (line[i] == '#') break;
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) &&
           line[i] != '#') {
      ++i;
    }
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

std::optional<double> parse_double(std::string_view s) {
  double v = 0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (!s.empty() && s[0] == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return v;
}

std::string where(const std::string& source, int line) {
  return source + ":" + std::to_string(line);
}

}  // namespace

void check_element_value(const std::string& element, ElementKind kind, double value) {
  if (!std::isfinite(value) || value <= 0) {
    std::ostringstream os;
    os << "element " << element << ": value " << value << " is out of range; a " << kind_name(kind)
       << " must be finite and > 0 (" << kind_unit(kind)
       << "); to short or open it, remove it or use a limit";
    throw ValueError(os.str());
  }
}

Netlist Netlist::parse(std::string_view text, const std::string& source) {
  Netlist net;
  net.source_ = source;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_no = 0;
  std::unordered_map<std::string, int> element_line, port_line;
  std::unordered_map<std::string, size_t> parameter_user;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto tokens = tokenize(line);
    if (tokens.empty()) continue;
    const Token& head = tokens[0];
    if (head.text == "port") {
      if (tokens.size() < 3 || tokens.size() > 4) {
        throw ParseError(source, line_no, head.column,
                         "a port statement is 'port NAME NODE [NODE]'; got " +
                             std::to_string(tokens.size()) + " fields");
      }
      if (!is_identifier(tokens[1].text)) {
        throw ParseError(source, line_no, tokens[1].column,
                         "invalid port name '" + tokens[1].text + "'");
      }
      for (size_t k = 2; k < tokens.size(); ++k) {
        if (!is_node_name(tokens[k].text)) {
          throw ParseError(
              source, line_no, tokens[k].column,
              "invalid node name '" + tokens[k].text + "'; use letters, digits and '_'");
        }
      }
      NetlistPort port;
      port.name = tokens[1].text;
      port.node_pos = canonical_node(tokens[2].text);
      port.node_neg =
          tokens.size() == 4 ? canonical_node(tokens[3].text) : std::string(kReferenceNode);
      port.line = line_no;
      port.column = head.column;
      if (port.node_pos == port.node_neg) {
        throw ParseError(source, line_no, tokens[2].column,
                         "port " + port.name + " joins node '" + port.node_pos +
                             "' to itself; its two nodes must differ");
      }
      if (const auto [it, fresh] = port_line.emplace(port.name, line_no); !fresh) {
        throw ParseError(source, line_no, tokens[1].column,
                         "duplicate port name '" + port.name + "' (first at line " +
                             std::to_string(it->second) + ")");
      }
      net.ports_.push_back(port);
      continue;
    }
    // Element statement.
    const char letter = head.text[0];
    if (letter != 'R' && letter != 'I' && letter != 'C') {
      throw ParseError(source, line_no, head.column,
                       "unknown element kind '" + std::string(1, letter) + "' in '" + head.text +
                           "'; a statement is 'R|I|C<name> NODE NODE [VALUE]' or 'port ...'");
    }
    if (!is_valid_element_name(head.text)) {
      throw ParseError(source, line_no, head.column,
                       "invalid element name '" + head.text + "'; use letters, digits and '_'");
    }
    if (tokens.size() < 3 || tokens.size() > 4) {
      throw ParseError(source, line_no, head.column,
                       "an element statement is 'NAME NODE NODE [VALUE]'; got " +
                           std::to_string(tokens.size()) + " fields");
    }
    for (size_t k = 1; k <= 2; ++k) {
      if (!is_node_name(tokens[k].text)) {
        throw ParseError(source, line_no, tokens[k].column,
                         "invalid node name '" + tokens[k].text + "'; use letters, digits and '_'");
      }
    }
    NetlistElement e;
    e.name = head.text;
    e.kind = kind_of_element_name(e.name);
    e.node_a = canonical_node(tokens[1].text);
    e.node_b = canonical_node(tokens[2].text);
    e.parameter = e.name;
    e.line = line_no;
    e.column = head.column;
    if (e.node_a == e.node_b) {
      throw ParseError(source, line_no, tokens[2].column,
                       "element " + e.name + " joins node '" + e.node_a +
                           "' to itself; its two nodes must differ");
    }
    if (tokens.size() == 4) {
      const Token& v = tokens[3];
      e.value_column = v.column;
      if (auto d = parse_double(v.text)) {
        try {
          check_element_value(e.name, e.kind, *d);
        } catch (const ValueError& err) {
          throw ParseError(source, line_no, v.column, err.what());
        }
        e.value = *d;
      } else if (is_identifier(v.text)) {
        e.parameter = v.text;
      } else {
        throw ParseError(
            source, line_no, v.column,
            "invalid value '" + v.text + "'; expected a number such as 2.5e8 or a parameter name");
      }
    }
    // Linear-time checks: the first element of each name and of each parameter.
    if (const auto [it, fresh] = element_line.emplace(e.name, line_no); !fresh) {
      throw ParseError(source, line_no, head.column,
                       "duplicate element name '" + e.name + "' (first at line " +
                           std::to_string(it->second) + ")");
    }
    if (const auto [it, fresh] = parameter_user.emplace(e.parameter, net.elements_.size());
        !fresh) {
      const NetlistElement& other = net.elements_[it->second];
      if (other.kind != e.kind) {
        throw ParseError(source, line_no, tokens.back().column,
                         "parameter '" + e.parameter + "' is a " + kind_name(other.kind) +
                             " at line " + std::to_string(other.line) + " but element " + e.name +
                             " is a " + kind_name(e.kind));
      }
    }
    net.elements_.push_back(e);
  }
  net.validate();
  return net;
}

Netlist Netlist::read_file(const std::string& path) {
  return parse(read_text_file(path, "netlist"), path);
}

Netlist Netlist::from_sp_network(const SpNetwork& network) {
  // Builds nodes recursively: a series chain gets fresh internal nodes, a parallel group shares
  // its two terminals.
  Netlist net;
  net.source_ = "<" + network.to_string() + ">";
  int next = 1;
  std::function<void(const SpNetwork&, const std::string&, const std::string&)> place =
      [&](const SpNetwork& n, const std::string& a, const std::string& b) {
        if (n.is_element()) {
          NetlistElement e;
          e.name = n.name();
          e.kind = n.kind();
          e.node_a = a;
          e.node_b = b;
          e.parameter = n.name();
          net.elements_.push_back(e);
          return;
        }
        if (n.type() == SpNetwork::Type::Parallel) {
          for (const auto& p : n.parts()) place(p, a, b);
          return;
        }
        std::string from = a;
        for (size_t i = 0; i < n.parts().size(); ++i) {
          const std::string to = i + 1 == n.parts().size() ? b : "n" + std::to_string(next++);
          place(n.parts()[i], from, to);
          from = to;
        }
      };
  place(network, "p", std::string(kReferenceNode));
  net.ports_.push_back({"P", "p", std::string(kReferenceNode), 0, 0});
  net.validate();
  return net;
}

std::vector<std::string> Netlist::port_names() const {
  std::vector<std::string> out;
  for (const auto& p : ports_) out.push_back(p.name);
  return out;
}

std::vector<std::string> Netlist::nodes() const {
  std::set<std::string> s;
  for (const auto& e : elements_) {
    s.insert(e.node_a);
    s.insert(e.node_b);
  }
  for (const auto& p : ports_) {
    s.insert(p.node_pos);
    s.insert(p.node_neg);
  }
  s.erase(std::string(kReferenceNode));
  std::vector<std::string> out(s.begin(), s.end());
  std::sort(out.begin(), out.end(),
            [](const std::string& a, const std::string& b) { return natural_less(a, b); });
  return out;
}

std::vector<std::string> Netlist::parameter_names() const {
  std::map<std::string, ElementKind> kinds;
  for (const auto& e : elements_) kinds[e.parameter] = e.kind;
  std::vector<std::string> out;
  for (const auto& [name, kind] : kinds) out.push_back(name);
  std::sort(out.begin(), out.end(), [&](const std::string& a, const std::string& b) {
    const int ka = kind_rank(kinds[a]), kb = kind_rank(kinds[b]);
    if (ka != kb) return ka < kb;
    return natural_less(a, b);
  });
  return out;
}

ElementKind Netlist::parameter_kind(const std::string& parameter) const {
  for (const auto& e : elements_) {
    if (e.parameter == parameter) return e.kind;
  }
  throw ValueError("no parameter named '" + parameter + "' in " + source_);
}

std::vector<std::pair<std::string, double>> Netlist::bound_values() const {
  std::vector<std::pair<std::string, double>> out;
  std::set<std::string> seen;
  for (const auto& e : elements_) {
    if (e.value && seen.insert(e.parameter).second) out.emplace_back(e.parameter, *e.value);
  }
  return out;
}

const NetlistElement* Netlist::find_element(std::string_view name) const {
  for (const auto& e : elements_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string Netlist::to_text() const {
  std::ostringstream os;
  for (const auto& e : elements_) {
    os << e.name << ' ' << e.node_a << ' ' << e.node_b;
    if (e.value) {
      char buf[64];
      auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, *e.value);
      (void)ec;
      os << ' ' << std::string(buf, ptr);
    } else if (e.parameter != e.name) {
      os << ' ' << e.parameter;
    }
    os << '\n';
  }
  for (const auto& p : ports_) {
    os << "port " << p.name << ' ' << p.node_pos;
    if (p.node_neg != kReferenceNode) os << ' ' << p.node_neg;
    os << '\n';
  }
  return os.str();
}

void Netlist::add_element(NetlistElement element) { elements_.push_back(std::move(element)); }
void Netlist::add_port(NetlistPort port) { ports_.push_back(std::move(port)); }
void Netlist::remove_element(std::string_view name) {
  const auto it = std::find_if(elements_.begin(), elements_.end(),
                               [&](const NetlistElement& e) { return e.name == name; });
  if (it == elements_.end()) {
    throw ValueError("element '" + std::string(name) + "' is not in " + source_);
  }
  elements_.erase(it);
}

// Rules: at least one element and one port; unique element and port names; every port node is
// used by an element; every non-reference node has at least two connections (element terminals
// and port terminals); every element lies in a connected part that holds a port; the two nodes
// of each port are joined by a path of elements (else the port is an open circuit and has no
// impedance).
void Netlist::validate() const {
  if (elements_.empty()) throw TopologyError(source_ + ": the network has no elements");
  if (ports_.empty()) {
    throw TopologyError(source_ + ": the network has no ports; add e.g. 'port P a'");
  }
  std::map<std::string, int> degree;
  std::map<std::string, const NetlistElement*> first_user;
  for (const auto& e : elements_) {
    for (const auto* n : {&e.node_a, &e.node_b}) {
      ++degree[*n];
      if (!first_user.count(*n)) first_user[*n] = &e;
    }
  }
  for (const auto& p : ports_) {
    for (const auto* n : {&p.node_pos, &p.node_neg}) {
      if (*n == kReferenceNode) continue;
      if (!degree.count(*n)) {
        throw TopologyError(where(source_, p.line) + ": port " + p.name + ": node '" + *n +
                            "' is not connected to any element");
      }
    }
  }
  std::map<std::string, int> port_degree;
  for (const auto& p : ports_) {
    ++port_degree[p.node_pos];
    ++port_degree[p.node_neg];
  }
  for (const auto& [node, d] : degree) {
    if (node == kReferenceNode) continue;
    if (d + port_degree[node] < 2) {
      const NetlistElement* e = first_user[node];
      throw TopologyError(where(source_, e->line) + ": node '" + node +
                          "' has only one connection (element " + e->name +
                          "); a node needs at least two, or a port");
    }
  }
  // Connected parts by union-find over nodes (iterative: any chain length).
  NodeUnion parts;
  const auto find = [&](const std::string& node) { return parts.find(node); };
  for (const auto& e : elements_) parts.join(e.node_a, e.node_b);
  for (const auto& p : ports_) {
    if (find(p.node_pos) != find(p.node_neg)) {
      throw SingularNetworkError(where(source_, p.line) + ": port " + p.name +
                                 ": no path of elements joins node '" + p.node_pos + "' to node '" +
                                 p.node_neg +
                                 "'; the port is an open circuit and its impedance does not exist");
    }
  }
  std::set<std::string> port_parts;
  for (const auto& p : ports_) port_parts.insert(find(p.node_pos));
  for (const auto& e : elements_) {
    if (!port_parts.count(find(e.node_a))) {
      throw TopologyError(where(source_, e.line) + ": element " + e.name +
                          " lies in a part of the network that no port reaches");
    }
  }
}

}  // namespace hisnet
