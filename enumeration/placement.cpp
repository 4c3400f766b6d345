#include "enumeration/placement.h"

#include <algorithm>
#include <functional>
#include <map>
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

namespace {

// The parameter of candidate parameter `parameter` at `site`.
using ParameterNaming =
    std::function<std::string(const std::string& parameter, const std::string& site)>;

void check_one_port(const Netlist& candidate) {
  if (candidate.ports().size() != 1) {
    throw TopologyError("a candidate network needs exactly one port (its two terminals); " +
                        candidate.source() + " has " + std::to_string(candidate.ports().size()));
  }
}

// The host with the one-port `piece` at every site (see place_candidate).
Netlist place_piece(const Netlist& host, const std::vector<std::string>& sites,
                    const Netlist& piece, const std::string& what, const ParameterNaming& name_of) {
  check_sites(host, sites);
  check_one_port(piece);
  // Host parameters that stay after the sites are removed.
  std::set<std::string> host_parameters, host_elements, host_nodes;
  for (const auto& e : host.elements()) {
    host_elements.insert(e.name);
    if (std::find(sites.begin(), sites.end(), e.name) == sites.end()) {
      host_parameters.insert(e.parameter);
    }
  }
  for (const auto& n : host.nodes()) host_nodes.insert(n);
  for (const auto& site : sites) {
    for (const auto& pe : piece.elements()) {
      const std::string parameter = name_of(pe.parameter, site);
      if (host_parameters.count(parameter)) {
        throw ValueError("candidate parameter '" + parameter + "' (element " + pe.name + " of " +
                         what + ") clashes with a parameter of the host " + host.source() +
                         "; rename the host parameter or set a parameter suffix");
      }
    }
  }
  const NetlistPort& terminals = piece.ports().front();
  Netlist out = host;
  for (const auto& site : sites) {
    const NetlistElement replaced = site_element(host, site);
    out.remove_element(site);
    auto node = [&](const std::string& n) -> std::string {
      if (n == terminals.node_pos) return replaced.node_a;
      if (n == terminals.node_neg) return replaced.node_b;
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
      e.parameter = name_of(pe.parameter, site);
      e.node_a = node(pe.node_a);
      e.node_b = node(pe.node_b);
      e.line = replaced.line;
      e.column = replaced.column;
      out.add_element(std::move(e));
    }
  }
  out.validate();
  return out;
}

ParameterNaming shared_naming(const std::string& suffix) {
  return [suffix](const std::string& parameter, const std::string&) { return parameter + suffix; };
}

SitePlacement place_piece_at_sites(const Netlist& host, const std::vector<std::string>& listed,
                                   const Netlist& piece, const std::string& what,
                                   const SitePlacementOptions& options) {
  SitePlacement out;
  out.mirrored = options.mirror;
  out.sites = options.mirror ? mirrored_sites(host, listed) : listed;
  check_sites(host, out.sites);
  // The host's element order: the same set of sites is the same netlist (and cache key).
  std::map<std::string, std::size_t> line_order;
  for (const auto& e : host.elements()) line_order.emplace(e.name, line_order.size());
  std::sort(out.sites.begin(), out.sites.end(), [&](const std::string& a, const std::string& b) {
    return line_order.at(a) < line_order.at(b);
  });
  if (options.mirror && options.one_set) {
    out.netlist =
        place_piece(host, out.sites, piece, what, shared_naming(options.parameter_suffix));
  } else if (options.mirror) {
    std::map<std::string, std::string> pair;  // site -> the first of it and its mirror
    for (const auto& site : out.sites) {
      const std::string mirror = *mirror_element_name(site);
      pair[site] = line_order.at(site) < line_order.at(mirror) ? site : mirror;
    }
    const std::string suffix = options.parameter_suffix;
    out.netlist =
        place_piece(host, out.sites, piece, what,
                    [suffix, pair](const std::string& parameter, const std::string& site) {
                      return parameter + suffix + "@" + pair.at(site);
                    });
  } else {
    const std::string suffix = options.parameter_suffix;
    out.netlist = place_piece(host, out.sites, piece, what,
                              [suffix](const std::string& parameter, const std::string& site) {
                                return parameter + suffix + "@" + site;
                              });
  }
  std::set<std::string> host_parameters;
  for (const auto& e : host.elements()) {
    if (std::find(out.sites.begin(), out.sites.end(), e.name) == out.sites.end()) {
      host_parameters.insert(e.parameter);
    }
  }
  for (const auto& p : out.netlist.parameter_names()) {
    if (!host_parameters.count(p)) out.design_parameters.push_back(p);
  }
  return out;
}

}  // namespace

Netlist place_candidate(const Netlist& host, const std::vector<std::string>& sites,
                        const SpNetwork& candidate, const PlacementOptions& options) {
  return place_piece(host, sites, Netlist::from_sp_network(candidate), candidate.to_string(),
                     shared_naming(options.parameter_suffix));
}

Netlist place_candidate(const Netlist& host, const std::vector<std::string>& sites,
                        const Netlist& candidate, const PlacementOptions& options) {
  return place_piece(host, sites, candidate, candidate.source(),
                     shared_naming(options.parameter_suffix));
}

std::optional<std::string> mirror_element_name(std::string_view element) {
  const std::size_t underscore = element.find('_');
  if (underscore == std::string_view::npos || underscore + 1 >= element.size()) return std::nullopt;
  std::string out(element);
  char& side = out[underscore + 1];
  if (side == 'A') {
    side = 'B';
  } else if (side == 'B') {
    side = 'A';
  } else {
    return std::nullopt;
  }
  return out;
}

std::vector<std::string> mirrored_sites(const Netlist& host,
                                        const std::vector<std::string>& listed) {
  check_sites(host, listed);
  std::vector<std::string> out = listed;
  for (const auto& site : listed) {
    const auto mirror = mirror_element_name(site);
    if (!mirror || host.find_element(*mirror) == nullptr) {
      const std::string named = mirror ? " " + *mirror : " (by the naming rule X_A... <-> X_B...)";
      throw ValueError("element '" + site + "' to replace has no mirror" + named + " in the host " +
                       host.source() +
                       "; list the elements of each pipeline and place them without mirroring "
                       "(the no-mirror option)");
    }
    if (std::find(out.begin(), out.end(), *mirror) == out.end()) out.push_back(*mirror);
  }
  return out;
}

SitePlacement place_at_sites(const Netlist& host, const std::vector<std::string>& listed,
                             const SpNetwork& candidate, const SitePlacementOptions& options) {
  return place_piece_at_sites(host, listed, Netlist::from_sp_network(candidate),
                              candidate.to_string(), options);
}

SitePlacement place_at_sites(const Netlist& host, const std::vector<std::string>& listed,
                             const Netlist& candidate, const SitePlacementOptions& options) {
  return place_piece_at_sites(host, listed, candidate, candidate.source(), options);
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
