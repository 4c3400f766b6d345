#include "enumeration/bridge.h"

#include <gtest/gtest.h>

#include <set>

#include "network/errors.h"

namespace hisnet {
namespace {

EnumerationOptions exact(bool labelled = false) {
  EnumerationOptions o;
  o.mode = EnumerationMode::Exact;
  o.labelled = labelled;
  return o;
}

TEST(Bridges, FiveElementsOfOneKindGiveOnlyTheWheatstoneBridge) {
  const auto list = list_bridges({5, 0, 0}, exact());
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].id, "B1");
  EXPECT_EQ(list[0].edges, "R1(p,n1) R2(p,n2) R3(0,n1) R4(0,n2) R5(n1,n2)");
  EXPECT_EQ(list[0].key, "B[0-2:R 0-3:R 1-2:R 1-3:R 2-3:R]");
}

TEST(Bridges, SixElementsOfOneKindGiveSixExtensions) {
  // R + B, R | B, an outer arm or the middle arm doubled in series or in parallel.
  EXPECT_EQ(count_bridges({0, 6, 0}, EnumerationMode::Exact), 6u);
}

TEST(Bridges, KindsOnTheBridgeFollowItsSymmetry) {
  // The bridge's automorphisms (swap the middle nodes, swap the terminals) act on the four
  // outer arms as the Klein group and fix the middle arm.
  EXPECT_EQ(count_bridges({4, 0, 1}, EnumerationMode::Exact), 2u);         // C outer or middle
  EXPECT_EQ(count_bridges({3, 1, 1}, EnumerationMode::Exact), 5u);         // 3 + 1 + 1
  EXPECT_EQ(count_bridges({5, 0, 0}, EnumerationMode::Exact, true), 30u);  // 5! / 4
}

TEST(Bridges, UpToModeStartsAtFiveElements) {
  EnumerationOptions o;
  EXPECT_EQ(count_bridges({3, 1, 1}, EnumerationMode::UpTo), 5u);
  EXPECT_EQ(count_bridges({4, 0, 2}, EnumerationMode::UpTo),
            count_bridges({4, 0, 1}, EnumerationMode::Exact) +
                count_bridges({3, 0, 2}, EnumerationMode::Exact) +
                count_bridges({4, 0, 2}, EnumerationMode::Exact));
  EXPECT_TRUE(list_bridges({2, 1, 1}, o).empty());
}

TEST(Bridges, EveryBridgeIsATwoTerminalNetlistAndNotSeriesParallel) {
  std::set<std::string> edges;
  for (const auto& b : list_bridges({2, 2, 2})) {
    EXPECT_EQ(b.netlist.port_names(), std::vector<std::string>{"P"});
    EXPECT_NO_THROW(b.netlist.validate());
    EXPECT_TRUE(edges.insert(b.edges).second) << "duplicate " << b.edges;
    for (const auto& e : b.netlist.elements()) EXPECT_EQ(e.kind, kind_of_element_name(e.name));
  }
  EXPECT_EQ(edges.size(), count_bridges({2, 2, 2}, EnumerationMode::UpTo));
}

TEST(Bridges, BruteForceCensusReproducesTheSeriesParallelCatalogue) {
  // Independent of catalogue.h: graphs, terminal-preserving isomorphism, SP reduction.
  for (const Complexity m :
       {Complexity{1, 0, 0}, Complexity{3, 0, 0}, Complexity{5, 0, 0}, Complexity{6, 0, 0},
        Complexity{1, 1, 1}, Complexity{2, 2, 1}, Complexity{2, 2, 2}}) {
    EXPECT_EQ(detail::count_two_terminal_networks(m, false, true),
              count_networks(m, EnumerationMode::Exact))
        << m.to_string();
  }
  EXPECT_EQ(detail::count_two_terminal_networks({5, 0, 0}, true, true),
            count_networks({5, 0, 0}, EnumerationMode::Exact, true));
}

TEST(Bridges, OrderAndNamesAreDeterministic) {
  const auto a = list_bridges({3, 1, 2});
  const auto b = list_bridges({3, 1, 2});
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].edges, b[i].edges);
    EXPECT_EQ(a[i].id, "B" + std::to_string(i + 1));
  }
}

TEST(Bridges, TooManyElementsIsAClearError) {
  EXPECT_THROW(count_bridges({3, 3, 3}, EnumerationMode::UpTo), ValueError);
}

TEST(Bridges, LimitApplies) {
  EnumerationOptions o = exact();
  o.limit = 3;
  EXPECT_THROW(list_bridges({2, 2, 2}, o), OutputLimitError);
}

}  // namespace
}  // namespace hisnet
