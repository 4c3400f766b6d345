#include "enumeration/placement.h"

#include <algorithm>
#include <set>

#include "network/errors.h"

namespace hisnet {

namespace {

const NetlistElement& site_element(const Netlist& host, const std::string& site) {
  if (const NetlistElement* e = host.find_element(site)) return *e;
  std::string list;
  for (const auto& e : host.elements()) list += (list.empty() ? "" : ", ") + e.name;
  throw ValueError("element '" + site + "' to replace is not in the host " + host.source() +
                   "; its elements are " + list);
}

void check_sites(const Netlist& host, const std::vector<std::string>& sites) {
  if (sites.empty()) throw ValueError("no host element to replace; give e.g. --replace R_Aa,R_Ba");
  std::set<std::string> seen;
  for (const auto& s : sites) {
    site_element(host, s);
    if (!seen.insert(s).second) throw ValueError("element '" + s + "' is listed twice to replace");
  }
}

}  // namespace

std::vector<std::string> parse_element_list(std::string_view text, const std::string& source) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    const size_t end = comma == std::string_view::npos ? text.size() : comma;
    size_t a = start, b = end;
    while (a < b && (text[a] == ' ' || text[a] == '\t')) ++a;
    while (b > a && (text[b - 1] == ' ' || text[b - 1] == '\t')) --b;
    if (a == b) {
      throw ParseError(source, 1, static_cast<int>(start) + 1,
                       "empty element name; expected a list such as 'R_Aa,R_Ba'");
    }
    out.emplace_back(text.substr(a, b - a));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

Netlist place_candidate(const Netlist& host, const std::vector<std::string>& sites,
                        const SpNetwork& candidate, const PlacementOptions& options) {
  check_sites(host, sites);
  // Host parameters that stay after the sites are removed.
  std::set<std::string> host_parameters, host_elements, host_nodes;
  for (const auto& e : host.elements()) {
    host_elements.insert(e.name);
    if (std::find(sites.begin(), sites.end(), e.name) == sites.end()) {
      host_parameters.insert(e.parameter);
    }
  }
  for (const auto& n : host.nodes()) host_nodes.insert(n);
  for (const auto& name : candidate.element_names()) {
    const std::string parameter = name + options.parameter_suffix;
    if (host_parameters.count(parameter)) {
      throw ValueError("candidate parameter '" + parameter + "' (element " + name + " of " +
                       candidate.to_string() + ") clashes with a parameter of the host " +
                       host.source() + "; rename the host parameter or set a parameter suffix");
    }
  }
  const Netlist piece = Netlist::from_sp_network(candidate);
  Netlist out = host;
  for (const auto& site : sites) {
    const NetlistElement replaced = site_element(host, site);
    out.remove_element(site);
    auto node = [&](const std::string& n) -> std::string {
      if (n == "p") return replaced.node_a;
      if (n == kReferenceNode) return replaced.node_b;
      const std::string fresh = site + "_" + n;
      if (host_nodes.count(fresh)) {
        throw TopologyError("node '" + fresh + "' for the candidate at " + site +
                            " is already a node of the host " + host.source());
      }
      return fresh;
    };
    for (const auto& pe : piece.elements()) {
      NetlistElement e = pe;
      e.name = pe.name + "_" + site;
      if (host_elements.count(e.name)) {
        throw TopologyError("element '" + e.name + "' for the candidate at " + site +
                            " is already an element of the host " + host.source());
      }
      e.parameter = pe.name + options.parameter_suffix;
      e.node_a = node(pe.node_a);
      e.node_b = node(pe.node_b);
      e.value.reset();
      e.line = replaced.line;
      e.column = replaced.column;
      out.add_element(std::move(e));
    }
  }
  out.validate();
  return out;
}

FamilyContext family_context_of_sites(const Netlist& host, const std::vector<std::string>& sites) {
  check_sites(host, sites);
  std::set<std::string> port_nodes;
  for (const auto& p : host.ports()) {
    port_nodes.insert(p.node_pos);
    port_nodes.insert(p.node_neg);
  }
  for (const auto& site : sites) {
    const NetlistElement& e = site_element(host, site);
    bool in_series_with_compliance = false;
    for (const std::string& n : {e.node_a, e.node_b}) {
      if (n == kReferenceNode || port_nodes.count(n)) continue;
      std::vector<const NetlistElement*> others;
      for (const auto& o : host.elements()) {
        if (o.name != e.name && (o.node_a == n || o.node_b == n)) others.push_back(&o);
      }
      if (others.size() == 1 && others[0]->kind == ElementKind::Compliance) {
        in_series_with_compliance = true;
      }
    }
    if (!in_series_with_compliance) return FamilyContext::Standalone;
  }
  return FamilyContext::SeriesCompliance;
}

}  // namespace hisnet
