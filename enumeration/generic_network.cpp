#include "enumeration/generic_network.h"

#include <algorithm>
#include <array>
#include <map>

#include "enumeration/canonical.h"
#include "enumeration/catalogue.h"
#include "enumeration/family.h"
#include "network/errors.h"

namespace hisnet {

namespace {

using Type = SpNetwork::Type;

// A mutable copy of a network's tree, operands in canonical order.
struct Node {
  Type type = Type::Element;
  std::string name;
  ElementKind kind{};
  std::vector<Node> parts;
};

SpNetwork to_network(const Node& n) {
  if (n.type == Type::Element) return SpNetwork::element(n.name);
  std::vector<SpNetwork> parts;
  for (const auto& p : n.parts) parts.push_back(to_network(p));
  return n.type == Type::Series ? SpNetwork::series(std::move(parts))
                                : SpNetwork::parallel(std::move(parts));
}

Node element_node(const std::string& name, ElementKind kind) {
  Node e;
  e.name = name;
  e.kind = kind;
  return e;
}

// Inserts one round of slots (see the header for the rules).
class SlotInserter {
 public:
  SlotInserter(ElementKind free_kind, int round, std::vector<GenericSlot>& slots)
      : free_(free_kind), round_(round), slots_(slots) {
    for (const auto& s : slots) next_ = std::max(next_, number_of(s.name));
  }

  Node insert(const Node& v, std::optional<Type> parent) {
    const bool want_series = !parent || *parent == Type::Parallel;
    const bool want_parallel = !parent || *parent == Type::Series;
    std::optional<std::string> series_name, parallel_name;
    if (want_series && !merges(v, Type::Series)) series_name = add_slot(SlotPosition::Series);
    Node out = v;
    out.parts.clear();
    for (const auto& p : v.parts) out.parts.push_back(insert(p, v.type));
    if (want_parallel && !merges(v, Type::Parallel)) {
      parallel_name = add_slot(SlotPosition::Parallel);
    }
    // At the root, the slot of the root's own type joins it first and the other one wraps
    // both (docs/MODEL.md: GN1 = (... + C_1) | C_4, GN2 = (... | C_4) + C_1).
    if (v.type == Type::Parallel) {
      if (parallel_name) out = join(std::move(out), Type::Parallel, *parallel_name);
      if (series_name) out = join(std::move(out), Type::Series, *series_name);
    } else {
      if (series_name) out = join(std::move(out), Type::Series, *series_name);
      if (parallel_name) out = join(std::move(out), Type::Parallel, *parallel_name);
    }
    return out;
  }

  bool added() const { return added_; }

 private:
  static int number_of(const std::string& slot_name) {
    return std::stoi(slot_name.substr(slot_name.find('_') + 1));
  }
  // True when a free element joined to v in a composition of type t would merge with one:
  // v is a free element, or v's flattened t-chain holds one.
  bool merges(const Node& v, Type t) const {
    if (v.type == Type::Element) return v.kind == free_;
    if (v.type != t) return false;
    for (const auto& p : v.parts) {
      if (merges(p, t)) return true;
    }
    return false;
  }
  std::string add_slot(SlotPosition position) {
    const std::string name = std::string(1, kind_letter(free_)) + "_" + std::to_string(++next_);
    const bool compliance = free_ == ElementKind::Compliance;
    // Series slots vanish as shorts, parallel slots as opens.
    const bool to_short = position == SlotPosition::Series;
    const ValueLimit unused = (to_short != compliance) ? ValueLimit::Zero : ValueLimit::Infinity;
    slots_.push_back({name, position, unused, round_});
    added_ = true;
    return name;
  }
  // Always a new binary node, so that later rounds still see every grouping as a node.
  Node join(Node v, Type t, const std::string& name) const {
    Node j;
    j.type = t;
    j.parts.push_back(std::move(v));
    j.parts.push_back(element_node(name, free_));
    return j;
  }

  ElementKind free_;
  int round_;
  std::vector<GenericSlot>& slots_;
  int next_ = 0;
  bool added_ = false;
};

// Binary trees over a content (every compound has two operands; a series may hold a series),
// one per tree up to swapping operands. Leaves carry kinds only; key() orders and dedups them.
class BinaryBackbones {
 public:
  std::vector<Node> of(const Complexity& m) {
    const std::string id = m.to_string();
    if (auto it = memo_.find(id); it != memo_.end()) return it->second;
    std::vector<Node> out;
    if (m.total() == 1) {
      const ElementKind k = m.R   ? ElementKind::Resistance
                            : m.I ? ElementKind::Inertance
                                  : ElementKind::Compliance;
      out.push_back(element_node(std::string(1, kind_letter(k)), k));
    } else {
      std::map<std::string, Node> unique;
      for (int r = 0; r <= m.R; ++r) {
        for (int i = 0; i <= m.I; ++i) {
          for (int c = 0; c <= m.C; ++c) {
            const Complexity a{r, i, c}, b{m.R - r, m.I - i, m.C - c};
            if (a.total() == 0 || b.total() == 0) continue;
            for (const Node& x : of(a)) {
              for (const Node& y : of(b)) {
                for (Type t : {Type::Series, Type::Parallel}) {
                  Node j;
                  j.type = t;
                  const bool swap = less(y, x);
                  j.parts.push_back(swap ? y : x);
                  j.parts.push_back(swap ? x : y);
                  unique.emplace(key(j), std::move(j));
                }
              }
            }
          }
        }
      }
      for (auto& [k, n] : unique) out.push_back(std::move(n));
      std::sort(out.begin(), out.end(), [](const Node& a, const Node& b) { return less(a, b); });
    }
    memo_[id] = out;
    return out;
  }

  // Order: fewer leaves, then the key text (kinds spelled a < b < c for R < I < C).
  static bool less(const Node& a, const Node& b) {
    const int la = leaves(a), lb = leaves(b);
    if (la != lb) return la < lb;
    return key(a) < key(b);
  }

 private:
  static int leaves(const Node& n) {
    if (n.type == Type::Element) return 1;
    return leaves(n.parts[0]) + leaves(n.parts[1]);
  }
  static std::string key(const Node& n) {
    if (n.type == Type::Element) return std::string(1, static_cast<char>('a' + kind_rank(n.kind)));
    return "(" + key(n.parts[0]) + (n.type == Type::Series ? "+" : "|") + key(n.parts[1]) + ")";
  }
  std::map<std::string, std::vector<Node>> memo_;
};

// Names leaves in depth-first order: the bare letter for a kind that occurs once, else R1...
void name_leaves(Node& n, const std::array<int, 3>& totals, std::array<int, 3>& next) {
  if (n.type == Type::Element) {
    const int k = kind_rank(n.kind);
    n.name = std::string(1, kind_letter(n.kind));
    if (totals[k] > 1) n.name += std::to_string(++next[k]);
    return;
  }
  for (auto& p : n.parts) name_leaves(p, totals, next);
}

}  // namespace

ElementKind default_free_kind(const Complexity& content) {
  if (content.C > 0) return ElementKind::Compliance;
  if (content.I > 0) return ElementKind::Inertance;
  return ElementKind::Resistance;
}

std::vector<GenericNetwork> generic_networks(const Complexity& content,
                                             const GenericOptions& options) {
  if (content.total() <= 0) throw ValueError("generic networks need at least one element");
  const ElementKind free_kind = options.free_kind.value_or(default_free_kind(content));
  const int free_count = content.count(free_kind);
  if (free_count == 0) {
    throw ValueError(std::string("the free kind ") + kind_letter(free_kind) + " (" +
                     kind_name(free_kind) + ") is not in the content " + content.to_string());
  }
  Complexity backbone_content = content;
  (free_kind == ElementKind::Resistance  ? backbone_content.R
   : free_kind == ElementKind::Inertance ? backbone_content.I
                                         : backbone_content.C) = 0;
  std::vector<Node> backbones;
  const std::string first_slot = std::string(1, kind_letter(free_kind)) + "_1";
  if (backbone_content.total() == 0) {
    backbones.push_back(element_node(first_slot, free_kind));
  } else {
    backbones = BinaryBackbones().of(backbone_content);
    const std::array<int, 3> totals{backbone_content.R, backbone_content.I, backbone_content.C};
    for (Node& b : backbones) {
      std::array<int, 3> next{0, 0, 0};
      name_leaves(b, totals, next);
    }
  }
  std::vector<GenericNetwork> out;
  for (size_t b = 0; b < backbones.size(); ++b) {
    std::vector<GenericSlot> slots;
    Node tree = backbones[b];
    if (backbone_content.total() == 0) {
      const bool compliance = free_kind == ElementKind::Compliance;
      slots.push_back({first_slot, SlotPosition::Series,
                       compliance ? ValueLimit::Infinity : ValueLimit::Zero, 1});
    }
    for (int round = 1; round <= free_count; ++round) {
      SlotInserter inserter(free_kind, round, slots);
      Node next = inserter.insert(tree, std::nullopt);
      if (!inserter.added()) break;
      tree = std::move(next);
    }
    out.push_back(
        {"GN" + std::to_string(b + 1), to_network(backbones[b]), to_network(tree), slots});
  }
  return out;
}

namespace {

// What a subnetwork can become under limits of its elements.
struct Reach {
  bool can_short = false, can_open = false;
  std::map<std::string, SpNetwork> networks;  // by catalogue text
};

void add_reduced(Reach& r, const SpNetwork& n) {
  SpNetwork c = canonical_network(merge_same_kind_siblings(n));
  std::string key = c.to_string();
  r.networks.emplace(std::move(key), std::move(c));
}

Reach combine(const Reach& a, const Reach& b, Type type) {
  const bool series = type == Type::Series;
  Reach out;
  // Series: a short is neutral and an open absorbs; parallel the other way round.
  out.can_short = series ? (a.can_short && b.can_short) : (a.can_short || b.can_short);
  out.can_open = series ? (a.can_open || b.can_open) : (a.can_open && b.can_open);
  const bool a_neutral = series ? a.can_short : a.can_open;
  const bool b_neutral = series ? b.can_short : b.can_open;
  if (a_neutral) {
    for (const auto& [k, n] : b.networks) out.networks.emplace(k, n);
  }
  if (b_neutral) {
    for (const auto& [k, n] : a.networks) out.networks.emplace(k, n);
  }
  for (const auto& [ka, na] : a.networks) {
    const SpNetwork x = na.renamed([](const std::string& s) { return s + "a"; });
    for (const auto& [kb, nb] : b.networks) {
      const SpNetwork y = nb.renamed([](const std::string& s) { return s + "b"; });
      add_reduced(out, series ? SpNetwork::series({x, y}) : SpNetwork::parallel({x, y}));
    }
  }
  return out;
}

Reach reach(const SpNetwork& n) {
  if (n.is_element()) {
    Reach r;
    r.can_short = r.can_open = true;
    add_reduced(r, n);
    return r;
  }
  Reach acc = reach(n.parts().front());
  for (size_t i = 1; i < n.parts().size(); ++i) acc = combine(acc, reach(n.parts()[i]), n.type());
  return acc;
}

}  // namespace

std::vector<SpNetwork> reachable_networks(const SpNetwork& network) {
  const Reach r = reach(network);
  std::vector<SpNetwork> out;
  for (const auto& [k, n] : r.networks) out.push_back(n);
  std::sort(out.begin(), out.end(), [](const SpNetwork& a, const SpNetwork& b) {
    const int c = compare_shapes(a, b);
    return c != 0 ? c < 0 : a.to_string() < b.to_string();
  });
  return out;
}

}  // namespace hisnet
