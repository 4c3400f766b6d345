#include "enumeration/bridge.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "enumeration/species_space.h"
#include "network/errors.h"

namespace hisnet {

namespace {

using detail::SpeciesSpace;

// Node 0 and node 1 are the terminals; edges are (u, v) with u < v.
struct Edge {
  int u, v, species;
  auto operator<=>(const Edge&) const = default;
};
using EdgeList = std::vector<Edge>;

// Node maps that keep the terminal pair: terminal swap × internal permutations.
std::vector<std::vector<int>> terminal_preserving_maps(int nodes) {
  std::vector<std::vector<int>> out;
  std::vector<int> internal;
  for (int i = 2; i < nodes; ++i) internal.push_back(i);
  for (int swap = 0; swap < 2; ++swap) {
    std::vector<int> perm = internal;
    do {
      std::vector<int> map(nodes);
      map[0] = swap ? 1 : 0;
      map[1] = swap ? 0 : 1;
      for (size_t k = 0; k < perm.size(); ++k) map[k + 2] = perm[k];
      out.push_back(map);
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
  return out;
}

EdgeList mapped(const EdgeList& edges, const std::vector<int>& map) {
  EdgeList out;
  out.reserve(edges.size());
  for (const Edge& e : edges) {
    const int a = map[e.u], b = map[e.v];
    out.push_back({std::min(a, b), std::max(a, b), e.species});
  }
  std::sort(out.begin(), out.end());
  return out;
}

EdgeList canonical(const EdgeList& edges, const std::vector<std::vector<int>>& maps) {
  EdgeList best;
  for (const auto& m : maps) {
    EdgeList c = mapped(edges, m);
    if (best.empty() || c < best) best = std::move(c);
  }
  return best;
}

// Every edge on a simple path between the terminals (which also means connected).
bool every_edge_on_a_terminal_path(int nodes, const EdgeList& edges) {
  std::vector<bool> used(edges.size(), false), on_path(nodes, false);
  std::vector<int> path_edges;
  std::function<void(int)> walk = [&](int at) {
    if (at == 1) {
      for (int e : path_edges) used[e] = true;
      return;
    }
    on_path[at] = true;
    for (size_t k = 0; k < edges.size(); ++k) {
      const Edge& e = edges[k];
      const int next = e.u == at ? e.v : e.v == at ? e.u : -1;
      if (next < 0 || on_path[next]) continue;
      path_edges.push_back(static_cast<int>(k));
      walk(next);
      path_edges.pop_back();
    }
    on_path[at] = false;
  };
  walk(0);
  return std::all_of(used.begin(), used.end(), [](bool b) { return b; });
}

// Series and parallel reductions down to one edge between the terminals?
bool is_series_parallel(int nodes, EdgeList edges) {
  for (bool changed = true; changed;) {
    changed = false;
    // Parallel: two edges with the same ends.
    std::sort(edges.begin(), edges.end());
    for (size_t k = 1; k < edges.size(); ++k) {
      if (edges[k].u == edges[k - 1].u && edges[k].v == edges[k - 1].v) {
        edges.erase(edges.begin() + static_cast<long>(k));
        changed = true;
        break;
      }
    }
    if (changed) continue;
    // Series: an internal node with exactly two edge ends.
    for (int n = 2; n < nodes && !changed; ++n) {
      std::vector<size_t> at;
      for (size_t k = 0; k < edges.size(); ++k) {
        if (edges[k].u == n || edges[k].v == n) at.push_back(k);
      }
      if (at.size() != 2) continue;
      const Edge a = edges[at[0]], b = edges[at[1]];
      const int x = a.u == n ? a.v : a.u, y = b.u == n ? b.v : b.u;
      if (x == y) continue;  // not admitted anyway (a dangling loop)
      edges.erase(edges.begin() + static_cast<long>(at[1]));
      edges.erase(edges.begin() + static_cast<long>(at[0]));
      edges.push_back({std::min(x, y), std::max(x, y), 0});
      changed = true;
    }
  }
  return edges.size() == 1 && edges[0].u == 0 && edges[0].v == 1;
}

struct KindlessGraph {
  int nodes;
  EdgeList edges;  // canonical, species 0
};

// Admitted kindless graphs with `e` edges on at most `max_nodes` nodes, SP or not.
std::vector<KindlessGraph> kindless_graphs(int e, bool series_parallel) {
  std::vector<KindlessGraph> out;
  // A non-SP graph has at most e - 1 nodes; an SP one at most e + 1 (a chain).
  const int max_nodes = series_parallel ? e + 1 : e - 1;
  for (int nodes = 2; nodes <= max_nodes; ++nodes) {
    std::vector<std::array<int, 2>> pairs;
    for (int a = 0; a < nodes; ++a) {
      for (int b = a + 1; b < nodes; ++b) pairs.push_back({a, b});
    }
    const auto maps = terminal_preserving_maps(nodes);
    std::set<EdgeList> seen;
    std::vector<int> pick(e, 0);  // non-decreasing pair indices
    for (;;) {
      EdgeList edges;
      std::vector<int> degree(nodes, 0);
      for (int p : pick) {
        edges.push_back({pairs[p][0], pairs[p][1], 0});
        ++degree[pairs[p][0]];
        ++degree[pairs[p][1]];
      }
      bool ok = degree[0] >= 1 && degree[1] >= 1;
      for (int n = 2; n < nodes && ok; ++n) ok = degree[n] >= 2;
      if (ok && every_edge_on_a_terminal_path(nodes, edges) &&
          is_series_parallel(nodes, edges) == series_parallel) {
        EdgeList c = canonical(edges, maps);
        if (seen.insert(c).second) out.push_back({nodes, std::move(c)});
      }
      // Next non-decreasing sequence.
      int k = e - 1;
      while (k >= 0 && pick[k] == static_cast<int>(pairs.size()) - 1) --k;
      if (k < 0) break;
      ++pick[k];
      for (int j = k + 1; j < e; ++j) pick[j] = pick[k];
    }
  }
  return out;
}

// Distinct species assignments of `species` (sorted) to a kindless graph's edges, canonical.
std::vector<EdgeList> kinded(const KindlessGraph& g, std::vector<int> species) {
  std::vector<std::vector<int>> automorphisms;
  for (const auto& m : terminal_preserving_maps(g.nodes)) {
    if (mapped(g.edges, m) == g.edges) automorphisms.push_back(m);
  }
  std::set<EdgeList> out;
  std::sort(species.begin(), species.end());
  do {
    EdgeList e = g.edges;
    for (size_t k = 0; k < e.size(); ++k) e[k].species = species[k];
    out.insert(canonical(e, automorphisms));
  } while (std::next_permutation(species.begin(), species.end()));
  return {out.begin(), out.end()};
}

std::vector<int> species_list(const SpeciesSpace& space, std::uint32_t m) {
  std::vector<int> out;
  for (int s = 0; s < space.species_count(); ++s) {
    for (int d = 0; d < space.digit(m, s); ++d) out.push_back(s);
  }
  return out;
}

// ---- Canonical form up to isomorphism and commuting series/parallel compositions ----------

// A composite edge label: an element, a series or parallel group, or a prime (bridge) block.
struct Label {
  char type = 'e';  // e, S, P, B
  std::string text;
  std::vector<Label> parts;  // S and P
};

Label atom(const std::string& name) { return {'e', name, {}}; }

Label group(char type, const Label& a, const Label& b) {
  Label out{type, "", {}};
  for (const Label* x : {&a, &b}) {
    if (x->type == type) {
      out.parts.insert(out.parts.end(), x->parts.begin(), x->parts.end());
    } else {
      out.parts.push_back(*x);
    }
  }
  std::sort(out.parts.begin(), out.parts.end(),
            [](const Label& l, const Label& r) { return l.text < r.text; });
  out.text = std::string(1, type) + "(";
  for (size_t k = 0; k < out.parts.size(); ++k) out.text += (k ? "," : "") + out.parts[k].text;
  out.text += ")";
  return out;
}

Label group_of(char type, std::vector<Label> parts) {
  Label acc = parts.front();
  for (size_t k = 1; k < parts.size(); ++k) acc = group(type, acc, parts[k]);
  return acc;
}

struct LEdge {
  int u, v;
  Label label;
};

// Series and parallel reductions with labels, until none applies.
void reduce(std::vector<LEdge>& edges, int s, int t) {
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t a = 0; a < edges.size() && !changed; ++a) {
      for (size_t b = a + 1; b < edges.size() && !changed; ++b) {
        const bool same = (edges[a].u == edges[b].u && edges[a].v == edges[b].v) ||
                          (edges[a].u == edges[b].v && edges[a].v == edges[b].u);
        if (!same) continue;
        edges[a].label = group('P', edges[a].label, edges[b].label);
        edges.erase(edges.begin() + static_cast<long>(b));
        changed = true;
      }
    }
    if (changed) continue;
    std::map<int, std::vector<size_t>> at;
    for (size_t k = 0; k < edges.size(); ++k) {
      at[edges[k].u].push_back(k);
      at[edges[k].v].push_back(k);
    }
    for (const auto& [n, list] : at) {
      if (n == s || n == t || list.size() != 2) continue;
      const LEdge a = edges[list[0]], b = edges[list[1]];
      const int x = a.u == n ? a.v : a.u, y = b.u == n ? b.v : b.u;
      edges.erase(edges.begin() + static_cast<long>(std::max(list[0], list[1])));
      edges.erase(edges.begin() + static_cast<long>(std::min(list[0], list[1])));
      edges.push_back({x, y, group('S', a.label, b.label)});
      changed = true;
      break;
    }
  }
}

bool connected_without(const std::vector<LEdge>& edges, int from, int to, int removed) {
  std::set<int> seen{from};
  std::vector<int> stack{from};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n == to) return true;
    for (const LEdge& e : edges) {
      for (const auto& [a, b] : {std::pair{e.u, e.v}, std::pair{e.v, e.u}}) {
        if (a == n && b != removed && seen.insert(b).second) stack.push_back(b);
      }
    }
  }
  return false;
}

Label canonical_label(std::vector<LEdge> edges, int s, int t);

// Splits edges into groups connected through nodes other than `stops`.
std::vector<std::vector<LEdge>> groups_through(const std::vector<LEdge>& edges,
                                               const std::set<int>& stops) {
  std::vector<int> group_of_edge(edges.size(), -1);
  int groups = 0;
  for (size_t k = 0; k < edges.size(); ++k) {
    if (group_of_edge[k] >= 0) continue;
    group_of_edge[k] = groups;
    std::vector<size_t> stack{k};
    while (!stack.empty()) {
      const LEdge& e = edges[stack.back()];
      stack.pop_back();
      for (int n : {e.u, e.v}) {
        if (stops.count(n)) continue;
        for (size_t j = 0; j < edges.size(); ++j) {
          if (group_of_edge[j] < 0 && (edges[j].u == n || edges[j].v == n)) {
            group_of_edge[j] = groups;
            stack.push_back(j);
          }
        }
      }
    }
    ++groups;
  }
  std::vector<std::vector<LEdge>> out(groups);
  for (size_t k = 0; k < edges.size(); ++k) out[group_of_edge[k]].push_back(edges[k]);
  return out;
}

Label prime_label(const std::vector<LEdge>& edges, int s, int t) {
  std::vector<int> nodes;
  for (const LEdge& e : edges) {
    for (int n : {e.u, e.v}) {
      if (n != s && n != t && std::find(nodes.begin(), nodes.end(), n) == nodes.end()) {
        nodes.push_back(n);
      }
    }
  }
  std::sort(nodes.begin(), nodes.end());
  std::string best;
  for (int swap = 0; swap < 2; ++swap) {
    std::vector<int> perm(nodes.size());
    for (size_t k = 0; k < perm.size(); ++k) perm[k] = static_cast<int>(k) + 2;
    do {
      std::map<int, int> map{{s, swap ? 1 : 0}, {t, swap ? 0 : 1}};
      for (size_t k = 0; k < nodes.size(); ++k) map[nodes[k]] = perm[k];
      std::vector<std::string> items;
      for (const LEdge& e : edges) {
        const int a = map[e.u], b = map[e.v];
        items.push_back(std::to_string(std::min(a, b)) + "-" + std::to_string(std::max(a, b)) +
                        ":" + e.label.text);
      }
      std::sort(items.begin(), items.end());
      std::string text;
      for (const auto& i : items) text += (text.empty() ? "" : " ") + i;
      if (best.empty() || text < best) best = text;
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
  return {'B', "B[" + best + "]", {}};
}

Label canonical_label(std::vector<LEdge> edges, int s, int t) {
  reduce(edges, s, t);
  if (edges.size() == 1) return edges[0].label;
  // Series: cut vertices between the terminals split the network into blocks.
  std::set<int> cuts;
  for (const LEdge& e : edges) {
    for (int n : {e.u, e.v}) {
      if (n != s && n != t && !cuts.count(n) && !connected_without(edges, s, t, n)) cuts.insert(n);
    }
  }
  if (!cuts.empty()) {
    std::vector<Label> blocks;
    std::set<int> stops = cuts;
    stops.insert(s);
    stops.insert(t);
    // Each group joins two consecutive stops; groups on the same pair form one block.
    std::map<std::pair<int, int>, std::vector<LEdge>> by_ends;
    for (const auto& g : groups_through(edges, stops)) {
      std::set<int> ends;
      for (const LEdge& e : g) {
        if (stops.count(e.u)) ends.insert(e.u);
        if (stops.count(e.v)) ends.insert(e.v);
      }
      HISNET_DEMAND(ends.size() == 2);
      auto& block = by_ends[{*ends.begin(), *ends.rbegin()}];
      block.insert(block.end(), g.begin(), g.end());
    }
    for (const auto& [ends, block] : by_ends) {
      blocks.push_back(canonical_label(block, ends.first, ends.second));
    }
    return group_of('S', blocks);
  }
  // Parallel: parts that meet only at the terminals.
  const auto parts = groups_through(edges, {s, t});
  if (parts.size() >= 2) {
    std::vector<Label> labels;
    for (const auto& p : parts) labels.push_back(canonical_label(p, s, t));
    return group_of('P', labels);
  }
  return prime_label(edges, s, t);
}

std::string canonical_key(const SpeciesSpace& space, const EdgeList& edges) {
  std::vector<LEdge> l;
  for (const Edge& e : edges) {
    const auto& sp = space.species(e.species);
    l.push_back(
        {e.u, e.v, atom(space.labelled() ? sp.name : std::string(1, kind_letter(sp.kind)))});
  }
  return canonical_label(l, 0, 1).text;
}

// Networks of content m, one per class: key → the smallest edge list of the class.
std::map<std::string, EdgeList> networks_of(const SpeciesSpace& space, std::uint32_t m,
                                            bool series_parallel,
                                            std::map<int, std::vector<KindlessGraph>>& graphs) {
  const int e = space.size(m);
  auto it = graphs.find(e);
  if (it == graphs.end()) it = graphs.emplace(e, kindless_graphs(e, series_parallel)).first;
  std::map<std::string, EdgeList> out;
  for (const auto& g : it->second) {
    for (auto& k : kinded(g, species_list(space, m))) {
      const std::string key = canonical_key(space, k);
      auto [pos, inserted] = out.emplace(key, k);
      if (!inserted && k < pos->second) pos->second = std::move(k);
    }
  }
  return out;
}

std::string node_name(int n) {
  return n == 0 ? "p" : n == 1 ? std::string(kReferenceNode) : "n" + std::to_string(n - 1);
}

BridgeNetwork make_bridge(const SpeciesSpace& space, std::uint32_t m, const std::string& key,
                          const EdgeList& edges, std::uint64_t index) {
  BridgeNetwork b{index, "B" + std::to_string(index), Netlist(), space.content(m), "", key};
  std::vector<int> next(space.species_count(), 0);
  for (const Edge& e : edges) {
    const auto& sp = space.species(e.species);
    std::string name = sp.name;
    if (!space.labelled()) {
      name = std::string(1, kind_letter(sp.kind));
      if (space.digit(m, e.species) > 1) name += std::to_string(++next[e.species]);
    }
    NetlistElement el;
    el.name = name;
    el.kind = sp.kind;
    el.node_a = node_name(e.u);
    el.node_b = node_name(e.v);
    el.parameter = name;
    b.netlist.add_element(el);
    b.edges += (b.edges.empty() ? "" : " ") + name + "(" + el.node_a + "," + el.node_b + ")";
  }
  b.netlist.add_port({"P", "p", std::string(kReferenceNode), 0, 0});
  b.netlist.validate();
  return b;
}

void check_size(const Complexity& content, EnumerationMode mode) {
  if (content.total() > kMaxBridgeElements) {
    throw ValueError("bridge networks are enumerated by brute force for at most " +
                     std::to_string(kMaxBridgeElements) + " elements; " + content.to_string() +
                     " has " + std::to_string(content.total()) +
                     (mode == EnumerationMode::UpTo ? " (up-to mode includes every size)" : ""));
  }
}

// Calls visit(m, edges) for every bridge in id order.
template <class Visit>
void for_each_bridge(const SpeciesSpace& space, EnumerationMode mode, Visit&& visit) {
  std::map<int, std::vector<KindlessGraph>> graphs;
  const int n = space.size(space.full());
  for (int size = 5; size <= n; ++size) {
    for (std::uint32_t m : space.of_size(size)) {
      if (mode == EnumerationMode::Exact && m != space.full()) continue;
      for (const auto& [key, edges] : networks_of(space, m, false, graphs)) visit(m, key, edges);
    }
  }
}

}  // namespace

std::uint64_t count_bridges(const Complexity& content, EnumerationMode mode, bool labelled) {
  check_size(content, mode);
  const SpeciesSpace space(content, labelled);
  std::uint64_t n = 0;
  for_each_bridge(space, mode, [&](std::uint32_t, const std::string&, const EdgeList&) { ++n; });
  return n;
}

void enumerate_bridges(const Complexity& content, const EnumerationOptions& options,
                       const std::function<void(const BridgeNetwork&)>& sink) {
  check_size(content, options.mode);
  const SpeciesSpace space(content, options.labelled);
  struct Found {
    std::uint32_t m;
    std::string key;
    EdgeList edges;
  };
  std::vector<Found> all;
  for_each_bridge(space, options.mode,
                  [&](std::uint32_t m, const std::string& k, const EdgeList& e) {
                    all.push_back({m, k, e});
                  });
  check_output_limit(all.size(), options.limit,
                     std::string("the ") + to_string(options.mode) + " bridge listing of " +
                         content.to_string() + (options.labelled ? " (labelled)" : ""));
  std::uint64_t index = 0;
  for (const auto& f : all) sink(make_bridge(space, f.m, f.key, f.edges, ++index));
}

std::vector<BridgeNetwork> list_bridges(const Complexity& content,
                                        const EnumerationOptions& options) {
  std::vector<BridgeNetwork> out;
  enumerate_bridges(content, options, [&](const BridgeNetwork& b) { out.push_back(b); });
  return out;
}

std::uint64_t detail::count_two_terminal_networks(const Complexity& content, bool labelled,
                                                  bool series_parallel) {
  const SpeciesSpace space(content, labelled);
  std::map<int, std::vector<KindlessGraph>> graphs;
  if (space.size(space.full()) == 1) return series_parallel ? 1 : 0;
  return networks_of(space, space.full(), series_parallel, graphs).size();
}

}  // namespace hisnet
