#include "enumeration/limit_lattice.h"

#include <gtest/gtest.h>

#include <set>

#include "enumeration/catalogue.h"

namespace hisnet {
namespace {

std::vector<SpNetwork> standard_set() {
  std::vector<SpNetwork> out;
  for (const auto& e : list_networks(Complexity{1, 1, 1}, EnumerationOptions{})) {
    out.push_back(e.network);
  }
  return out;
}

TEST(LimitLattice, N17ContainsItsFourSimplerLimits) {
  const auto nets = standard_set();
  ASSERT_EQ(nets.size(), 17u);
  const auto lattice = limit_lattice(nets);
  // N17 = C | (R + I): R -> 0 gives I | C (N9), R -> inf and I -> inf open the branch R + I
  // and leave C (N3), I -> 0 gives R | C (N7), C -> 0 gives R + I (N4); C -> inf is a short.
  std::set<std::string> got;
  for (const auto& e : lattice[16]) got.insert(nets[e.target].to_string() + " via " + e.element);
  EXPECT_EQ(got, (std::set<std::string>{"I | C via R", "C via R", "C via I", "R | C via I",
                                        "R + I via C"}));
  for (const auto& e : lattice[16]) {
    EXPECT_EQ(e.names.count(e.element), 0u);  // the vanishing element is gone
    // every element left in the limit is mapped (an open branch takes its elements with it)
    EXPECT_EQ(e.names.size(), static_cast<std::size_t>(nets[e.target].size()));
  }
}

TEST(LimitLattice, EdgesPointToSmallerNetworksOnly) {
  const auto nets = standard_set();
  const auto lattice = limit_lattice(nets);
  for (std::size_t i = 0; i < nets.size(); ++i) {
    for (const auto& e : lattice[i]) {
      EXPECT_LT(nets[e.target].size(), nets[i].size()) << nets[i].to_string();
      // The map is a shape isomorphism: renaming the limit gives the target exactly.
      const LimitedNetwork l = limit(nets[i], e.element, e.to);
      ASSERT_EQ(l.kind, LimitedNetwork::Kind::Network);
      EXPECT_EQ(l.network->renamed([&](const std::string& n) { return e.names.at(n); }),
                nets[e.target])
          << nets[i].to_string() << " via " << e.element;
    }
  }
  EXPECT_TRUE(lattice[0].empty());  // R: both limits leave a short or an open
}

TEST(LimitLattice, ShapeIsomorphismMapsLabelledNetworks) {
  const auto a = parse_sp_network("Rb + (Ra | C)");
  const auto b = parse_sp_network("R1 + (R2 | C)");
  const auto m = shape_isomorphism(a, b);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->at("Rb"), "R1");
  EXPECT_EQ(m->at("Ra"), "R2");
  EXPECT_EQ(m->at("C"), "C");
  EXPECT_FALSE(shape_isomorphism(a, parse_sp_network("R1 | (R2 + C)")).has_value());
}

TEST(LimitLattice, LabelledLimitsOfALargerContentMapByStructure) {
  std::vector<SpNetwork> nets;
  for (const auto& e : list_networks(Complexity{2, 1, 1}, EnumerationOptions{})) {
    nets.push_back(e.network);
  }
  const auto lattice = limit_lattice(nets);
  std::size_t edges = 0;
  for (std::size_t i = 0; i < nets.size(); ++i) {
    for (const auto& e : lattice[i]) {
      ++edges;
      const LimitedNetwork l = limit(nets[i], e.element, e.to);
      EXPECT_EQ(l.network->renamed([&](const std::string& n) { return e.names.at(n); }),
                nets[e.target]);
    }
  }
  EXPECT_GT(edges, nets.size());  // most networks have several limits
}

}  // namespace
}  // namespace hisnet
