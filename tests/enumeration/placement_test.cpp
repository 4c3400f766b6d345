#include "enumeration/placement.h"

#include <gtest/gtest.h>

#include <set>

#include "network/errors.h"

namespace hisnet {
namespace {

Netlist host() { return Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net"); }

TEST(HostNetlist, SingleAxleHostHasTheModelLayout) {
  const Netlist h = host();
  EXPECT_EQ(h.port_names(), (std::vector<std::string>{"A1", "A2", "B1", "B2"}));
  EXPECT_EQ(h.parameter_names(), (std::vector<std::string>{"R_a", "R_l", "R_u", "C_A"}));
  const NetlistElement* a = h.find_element("R_Aa");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->node_a, "nA");
  EXPECT_EQ(a->node_b, "nA2");
  EXPECT_EQ(h.find_element("C_B")->parameter, "C_A");
  EXPECT_EQ(h.find_element("R_Bu")->parameter, "R_u");
}

std::set<std::string> names_of(const Netlist& n) {
  std::set<std::string> out;
  for (const auto& e : n.elements()) out.insert(e.name);
  return out;
}

TEST(Placement, CandidateReplacesEverySiteWithSharedParameters) {
  const Netlist placed = place_candidate(host(), {"R_Aa", "R_Ba"}, parse_sp_network("C | (R + I)"));
  const auto names = names_of(placed);
  EXPECT_FALSE(names.count("R_Aa"));
  EXPECT_FALSE(names.count("R_Ba"));
  for (const char* n : {"R_R_Aa", "I_R_Aa", "C_R_Aa", "R_R_Ba", "I_R_Ba", "C_R_Ba"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
  EXPECT_EQ(placed.parameter_names(),
            (std::vector<std::string>{"R", "R_l", "R_u", "I", "C", "C_A"}));
  for (const auto& e : placed.elements()) {
    EXPECT_EQ(kind_of_element_name(e.name), e.kind) << e.name;  // names keep the kind letter
  }
}

TEST(Placement, CandidateSitsBetweenTheReplacedElementsNodes) {
  const Netlist placed = place_candidate(host(), {"R_Aa"}, parse_sp_network("R + I"));
  const NetlistElement* r = placed.find_element("R_R_Aa");
  const NetlistElement* i = placed.find_element("I_R_Aa");
  ASSERT_TRUE(r && i);
  EXPECT_EQ(r->node_a, "nA");
  EXPECT_EQ(r->node_b, "R_Aa_n1");
  EXPECT_EQ(i->node_a, "R_Aa_n1");
  EXPECT_EQ(i->node_b, "nA2");
  EXPECT_TRUE(placed.find_element("R_Ba"));  // not a site: kept
}

TEST(Placement, UnknownSiteNamesItAndListsTheHostElements) {
  try {
    place_candidate(host(), {"R_Xa"}, parse_sp_network("R"));
    FAIL() << "no error";
  } catch (const ValueError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'R_Xa'"), std::string::npos) << m;
    EXPECT_NE(m.find("R_Au, R_Al, R_Aa, C_A"), std::string::npos) << m;
  }
}

TEST(Placement, ParameterClashWithTheHostIsAnError) {
  // A candidate element named like a host parameter would silently share it.
  EXPECT_THROW(place_candidate(host(), {"R_Aa"}, parse_sp_network("R_u + C")), ValueError);
  PlacementOptions o;
  o.parameter_suffix = "_N";
  const Netlist placed = place_candidate(host(), {"R_Aa"}, parse_sp_network("R_u + C"), o);
  EXPECT_EQ(placed.find_element("R_u_R_Aa")->parameter, "R_u_N");
}

TEST(Placement, EmptyOrRepeatedSitesAreErrors) {
  EXPECT_THROW(place_candidate(host(), {}, parse_sp_network("R")), ValueError);
  EXPECT_THROW(place_candidate(host(), {"R_Aa", "R_Aa"}, parse_sp_network("R")), ValueError);
}

TEST(Placement, ElementListParsing) {
  EXPECT_EQ(parse_element_list("R_Aa, R_Ba"), (std::vector<std::string>{"R_Aa", "R_Ba"}));
  EXPECT_THROW(parse_element_list("R_Aa,,R_Ba"), ParseError);
}

TEST(Placement, AccumulatorSitesAreInSeriesWithACompliance) {
  EXPECT_EQ(family_context_of_sites(host(), {"R_Aa", "R_Ba"}), FamilyContext::SeriesCompliance);
  EXPECT_EQ(family_context_of_sites(host(), {"R_Au"}), FamilyContext::Standalone);
  EXPECT_EQ(family_context_of_sites(host(), {"R_Aa", "R_Au"}), FamilyContext::Standalone);
}

}  // namespace
}  // namespace hisnet
