#include "enumeration/canonical.h"
#include "tests/enumeration/print_networks.h"

#include <gtest/gtest.h>

namespace hisnet {
namespace {

std::string canon(const std::string& text) {
  return canonical_network(parse_sp_network(text)).to_string();
}

TEST(CatalogueNaming, OrderOfSameKindElementsDoesNotMatter) {
  EXPECT_EQ(canon("R2 + R1"), "R1 + R2");
  EXPECT_EQ(canon("R1 + R2"), "R1 + R2");
  EXPECT_EQ(canon("Ra + Rb"), "R1 + R2");
  EXPECT_EQ(canon("R2 | (R1 + C)"), canon("R1 | (R2 + C)"));
}

TEST(CatalogueNaming, ASingleElementOfAKindKeepsTheBareLetter) {
  EXPECT_EQ(canon("Rx + (Iy | Cz)"), "R + (I | C)");
  EXPECT_EQ(canon("R7 + R3 + C9"), "R1 + R2 + C");
}

TEST(CatalogueNaming, NumbersFollowPrintOrderOfTheShapeSortedTree) {
  // Size comes first in shape order, so (R + C) precedes (R + I + C).
  EXPECT_EQ(canon("(Ra + Ib + Cc) | (Rd + Ce)"), "(R1 + C1) | (R2 + I + C2)");
  EXPECT_EQ(canon("(Rb + Ia) | (Rc + Cd)"), "(R1 + I) | (R2 + C)");
  EXPECT_EQ(canon("Ra | (Rb + C) | (Rc + C2)"), "R1 | (R2 + C1) | (R3 + C2)");
}

TEST(CatalogueNaming, DifferentShapesStayDifferent) {
  EXPECT_NE(canon("R1 + (R2 | C)"), canon("(R1 + R2) | C"));
  EXPECT_NE(compare_shapes(parse_sp_network("R + (I | C)"), parse_sp_network("I + (R | C)")), 0);
  EXPECT_EQ(compare_shapes(parse_sp_network("R1 + R2"), parse_sp_network("Rb + Ra")), 0);
}

TEST(CatalogueNaming, ShapeOrderPutsElementsFirstThenSmallerCompounds) {
  EXPECT_LT(compare_shapes(parse_sp_network("C"), parse_sp_network("R + I")), 0);
  EXPECT_LT(compare_shapes(parse_sp_network("R"), parse_sp_network("I")), 0);
  EXPECT_LT(compare_shapes(parse_sp_network("R + I"), parse_sp_network("R | I")), 0);
  EXPECT_LT(compare_shapes(parse_sp_network("R + I + C"), parse_sp_network("R + (I | C)")), 0);
}

}  // namespace
}  // namespace hisnet
