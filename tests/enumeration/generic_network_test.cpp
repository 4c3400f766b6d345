#include "enumeration/generic_network.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "enumeration/canonical.h"
#include "enumeration/catalogue.h"
#include "enumeration/family.h"
#include "network/errors.h"
#include "tests/enumeration/print_networks.h"

namespace hisnet {
namespace {

TEST(GenericNetworks, OneEachOfRICGivesModelGN1AndGN2UpToSlotLabels) {
  const auto gn = generic_networks({1, 1, 1});
  ASSERT_EQ(gn.size(), 2u);
  // docs/MODEL.md §7 with its C_2 (at I) and C_3 (at R) swapped: our slots follow canonical order.
  EXPECT_EQ(gn[0].id, "GN1");
  EXPECT_EQ(gn[0].backbone, parse_sp_network("R + I"));
  EXPECT_EQ(gn[0].network, parse_sp_network("((I | C_3) + (R | C_2) + C_1) | C_4"));
  EXPECT_EQ(gn[1].backbone, parse_sp_network("R | I"));
  EXPECT_EQ(gn[1].network, parse_sp_network("((I + C_3) | (R + C_2) | C_4) + C_1"));
}

TEST(GenericNetworks, UnusedSlotLimitsMatchTheModel) {
  const auto gn = generic_networks({1, 1, 1});
  auto limits = [](const GenericNetwork& g) {
    std::vector<std::pair<std::string, ValueLimit>> out;
    for (const auto& s : g.slots) out.emplace_back(s.name, s.unused);
    return out;
  };
  using V = std::vector<std::pair<std::string, ValueLimit>>;
  // GN1: C_1 → ∞ (short), C_2, C_3, C_4 → 0 (open).
  EXPECT_EQ(limits(gn[0]), (V{{"C_1", ValueLimit::Infinity},
                              {"C_2", ValueLimit::Zero},
                              {"C_3", ValueLimit::Zero},
                              {"C_4", ValueLimit::Zero}}));
  // GN2: C_1, C_2, C_3 → ∞ (short), C_4 → 0 (open).
  EXPECT_EQ(limits(gn[1]), (V{{"C_1", ValueLimit::Infinity},
                              {"C_2", ValueLimit::Infinity},
                              {"C_3", ValueLimit::Infinity},
                              {"C_4", ValueLimit::Zero}}));
}

// Keeps one slot and sends the others to their unused limits, with network/'s limit().
SpNetwork with_one_slot(const GenericNetwork& g, const std::string& kept) {
  SpNetwork n = g.network;
  for (const auto& s : g.slots) {
    if (s.name == kept) continue;
    const LimitedNetwork r = limit(n, s.name, s.unused);
    EXPECT_EQ(r.kind, LimitedNetwork::Kind::Network);
    n = *r.network;
  }
  return canonical_network(n);
}

TEST(GenericNetworks, EachSlotOfOneEachOfRICGivesTheModelLayouts) {
  const auto gn = generic_networks({1, 1, 1});
  std::set<SpNetwork> gn1, gn2;
  for (const auto& s : gn[0].slots) gn1.insert(with_one_slot(gn[0], s.name));
  for (const auto& s : gn[1].slots) gn2.insert(with_one_slot(gn[1], s.name));
  std::set<SpNetwork> want1, want2;
  for (const char* t : {"R + I + C", "R + (I | C)", "I + (R | C)", "C | (R + I)"}) {
    want1.insert(parse_sp_network(t));
  }
  for (const char* t : {"C + (R | I)", "R | (I + C)", "I | (R + C)", "R | I | C"}) {
    want2.insert(parse_sp_network(t));
  }
  EXPECT_EQ(gn1, want1);
  EXPECT_EQ(gn2, want2);
}

// Every assignment of {finite, 0, ∞} to the generic network's elements, applied with limit().
void collect_limits(const SpNetwork& n, const std::vector<std::string>& names, size_t i,
                    std::set<SpNetwork>& out) {
  if (i == names.size()) {
    out.insert(canonical_network(n));
    return;
  }
  collect_limits(n, names, i + 1, out);
  const auto present = n.element_names();
  if (std::find(present.begin(), present.end(), names[i]) == present.end()) return;  // gone
  for (ValueLimit to : {ValueLimit::Zero, ValueLimit::Infinity}) {
    const LimitedNetwork r = limit(n, names[i], to);
    if (r.kind == LimitedNetwork::Kind::Network) collect_limits(*r.network, names, i + 1, out);
  }
}

TEST(GenericNetworks, EveryCandidateOfOneEachOfRICIsALimitOfAGenericNetwork) {
  std::set<SpNetwork> reachable;
  for (const auto& g : generic_networks({1, 1, 1})) {
    collect_limits(g.network, g.network.element_names(), 0, reachable);
  }
  for (const auto& e : list_networks({1, 1, 1})) {
    EXPECT_TRUE(reachable.count(e.network)) << e.id << " " << e.network.to_string();
  }
}

TEST(GenericNetworks, BottomUpReachabilityAgreesWithBruteForceLimits) {
  for (const auto& g : generic_networks({1, 1, 1})) {
    std::set<SpNetwork> brute;
    collect_limits(g.network, g.network.element_names(), 0, brute);
    std::set<SpNetwork> reduced;
    for (const auto& n : brute) reduced.insert(canonical_network(merge_same_kind_siblings(n)));
    const auto fast = reachable_networks(g.network);
    EXPECT_EQ(std::set<SpNetwork>(fast.begin(), fast.end()), reduced) << g.id;
  }
}

// The claim of generic_network.h for other contents.
void expect_generic_networks_cover(const Complexity& m) {
  std::set<std::string> reachable;
  for (const auto& g : generic_networks(m)) {
    for (const auto& n : reachable_networks(g.network)) reachable.insert(n.to_string());
  }
  EnumerationOptions o;
  o.limit = 0;
  for (const auto& e : list_networks(m, o)) {
    const SpNetwork merged = canonical_network(merge_same_kind_siblings(e.network));
    EXPECT_TRUE(reachable.count(merged.to_string()))
        << m.to_string() << ": " << e.id << " " << e.network.to_string();
  }
}

TEST(GenericNetworks, CoverOneResistanceAndTwoCompliances) {
  expect_generic_networks_cover({1, 0, 2});
  const auto gn = generic_networks({1, 0, 2});
  ASSERT_EQ(gn.size(), 1u);
  EXPECT_EQ(gn[0].network, parse_sp_network("(((R | C_4) + C_1) | C_2) + C_3"));
}

TEST(GenericNetworks, CoverTwoResistancesAndOneInertance) {
  expect_generic_networks_cover({2, 1, 0});
  EXPECT_EQ(generic_networks({2, 1, 0}).size(), 2u);  // backbones R1 + R2 and R1 | R2
}

TEST(GenericNetworks, ThreeBackboneElementsNeedEveryGrouping) {
  // R1 + (C | (R2 + I)) needs the grouping (R2 + I) of the series R1 + R2 + I as a node.
  expect_generic_networks_cover({2, 1, 1});
  EXPECT_EQ(generic_networks({2, 1, 1}).size(), 8u);
}

TEST(GenericNetworks, CoverLargerContents) {
  for (const Complexity m :
       {Complexity{2, 1, 1}, Complexity{1, 1, 2}, Complexity{1, 2, 1}, Complexity{2, 0, 2},
        Complexity{0, 2, 2}, Complexity{1, 1, 3}, Complexity{3, 0, 0}, Complexity{0, 0, 3}}) {
    expect_generic_networks_cover(m);
  }
}

TEST(GenericNetworks, FreeKindMustBeInTheContent) {
  GenericOptions o;
  o.free_kind = ElementKind::Inertance;
  EXPECT_THROW(generic_networks({1, 0, 1}, o), ValueError);
  EXPECT_EQ(default_free_kind({1, 1, 0}), ElementKind::Inertance);
}

}  // namespace
}  // namespace hisnet
