// Placement at --replace sites (enumeration/placement.h, issue 13): mirroring by the naming rule
// X_A... <-> X_B..., shared symbols when mirrored, per-site symbols when not, candidates written
// as netlists, and the errors with their text.
#include <gtest/gtest.h>

#include <string>

#include "enumeration/placement.h"
#include "network/errors.h"

namespace hisnet {
namespace {

Netlist host() { return Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net"); }

TEST(SitePlacement, MirrorSwapsTheLetterAfterTheFirstUnderscore) {
  EXPECT_EQ(mirror_element_name("R_Aa"), "R_Ba");
  EXPECT_EQ(mirror_element_name("R_Bu"), "R_Au");
  EXPECT_EQ(mirror_element_name("C_A"), "C_B");
  EXPECT_EQ(mirror_element_name("R_Al2"), "R_Bl2");
  EXPECT_EQ(mirror_element_name("R_x"), std::nullopt);
  EXPECT_EQ(mirror_element_name("R1"), std::nullopt);
  EXPECT_EQ(mirror_element_name("R_"), std::nullopt);
}

TEST(SitePlacement, MirroredPlacementAddsEachMirrorAndSharesTheCandidateSymbols) {
  const SitePlacement p = place_at_sites(host(), {"R_Au", "R_Al"}, parse_sp_network("R + I"));
  EXPECT_EQ(p.sites, (std::vector<std::string>{"R_Au", "R_Al", "R_Bl", "R_Bu"}));  // host order
  EXPECT_TRUE(p.mirrored);
  EXPECT_EQ(p.design_parameters, (std::vector<std::string>{"R", "I"}));
  EXPECT_EQ(p.netlist.parameter_names(), (std::vector<std::string>{"R", "R_a", "I", "C_A"}));
  EXPECT_EQ(p.netlist.find_element("I_R_Bu")->parameter, "I");
  EXPECT_EQ(p.netlist.find_element("R_R_Bu")->node_a, "b2");  // R_Bu b2 nB
  EXPECT_EQ(p.netlist.find_element("I_R_Bu")->node_b, "nB");
}

TEST(SitePlacement, ListingAnElementAndItsMirrorIsTheSamePlacement) {
  const SitePlacement one = place_at_sites(host(), {"R_Aa"}, parse_sp_network("C | R"));
  const SitePlacement both = place_at_sites(host(), {"R_Aa", "R_Ba"}, parse_sp_network("C | R"));
  EXPECT_EQ(one.netlist.to_text(), both.netlist.to_text());
  EXPECT_EQ(one.sites, both.sites);
  EXPECT_EQ(both.sites, (std::vector<std::string>{"R_Aa", "R_Ba"}));
}

TEST(SitePlacement, MirroredPlacementEqualsThePlainPlacementAtBothSites) {
  const SitePlacement p = place_at_sites(host(), {"R_Ba"}, parse_sp_network("C | (R + I)"));
  const Netlist plain = place_candidate(host(), {"R_Aa", "R_Ba"}, parse_sp_network("C | (R + I)"));
  EXPECT_EQ(p.netlist.to_text(), plain.to_text());
}

TEST(SitePlacement, MissingMirrorSaysToListPerPipelineOrNotMirror) {
  const Netlist h = Netlist::parse(
      "R_Au a1 nA R_u\nR_Al a2 nA R_l\nR_x nA nA2 R_a\nC_A nA2 0 C_A\n"
      "R_Bl b1 nB R_l\nR_Bu b2 nB R_u\nR_y nB nB2 R_a\nC_B nB2 0 C_A\n"
      "port A1 a1\nport A2 a2\nport B1 b1\nport B2 b2\n",
      "odd.net");
  try {
    place_at_sites(h, {"R_x"}, parse_sp_network("R"));
    FAIL() << "no error";
  } catch (const ValueError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("element 'R_x' to replace has no mirror (by the naming rule"), m.npos) << m;
    EXPECT_NE(m.find("list the elements of each pipeline"), m.npos) << m;
    EXPECT_NE(m.find("no-mirror option"), m.npos) << m;
  }
  Netlist no_mirror = h;
  no_mirror.remove_element("C_B");
  no_mirror.add_element({"C_Bx", ElementKind::Compliance, "nB2", "0", "C_A", std::nullopt, 8, 1});
  try {
    place_at_sites(no_mirror, {"C_A"}, parse_sp_network("C"));
    FAIL() << "no error";
  } catch (const ValueError& e) {
    EXPECT_NE(std::string(e.what()).find("'C_A' to replace has no mirror C_B in the host odd.net"),
              std::string::npos)
        << e.what();
  }
  // Per pipeline, without mirroring, the same sites are fine.
  SitePlacementOptions o;
  o.mirror = false;
  EXPECT_EQ(place_at_sites(h, {"R_x", "R_y"}, parse_sp_network("R"), o).sites,
            (std::vector<std::string>{"R_x", "R_y"}));
}

TEST(SitePlacement, NoMirrorGivesEverySiteItsOwnSymbols) {
  SitePlacementOptions o;
  o.mirror = false;
  const SitePlacement p = place_at_sites(host(), {"R_Au", "R_Bu"}, parse_sp_network("R1 + C"), o);
  EXPECT_FALSE(p.mirrored);
  EXPECT_EQ(p.sites, (std::vector<std::string>{"R_Au", "R_Bu"}));
  EXPECT_EQ(p.netlist.find_element("R1_R_Au")->parameter, "R1@R_Au");
  EXPECT_EQ(p.netlist.find_element("R1_R_Bu")->parameter, "R1@R_Bu");
  EXPECT_EQ(p.design_parameters,
            (std::vector<std::string>{"R1@R_Au", "R1@R_Bu", "C@R_Au", "C@R_Bu"}));
  // A single site without mirroring: pipeline B keeps its host element.
  const SitePlacement single = place_at_sites(host(), {"R_Al"}, parse_sp_network("I"), o);
  EXPECT_TRUE(single.netlist.find_element("R_Bl"));
  EXPECT_EQ(single.design_parameters, (std::vector<std::string>{"I@R_Al"}));
}

TEST(SitePlacement, MirroredPairsCanHaveASetOfSymbolsEach) {
  SitePlacementOptions o;
  o.one_set = false;
  const SitePlacement p = place_at_sites(host(), {"R_Bl", "R_Au"}, parse_sp_network("R + I"), o);
  EXPECT_EQ(p.sites, (std::vector<std::string>{"R_Au", "R_Al", "R_Bl", "R_Bu"}));
  EXPECT_EQ(p.netlist.find_element("R_R_Au")->parameter, "R@R_Au");
  EXPECT_EQ(p.netlist.find_element("R_R_Bu")->parameter, "R@R_Au");  // R_Au's mirror
  EXPECT_EQ(p.netlist.find_element("I_R_Al")->parameter, "I@R_Al");
  EXPECT_EQ(p.netlist.find_element("I_R_Bl")->parameter, "I@R_Al");  // named by the first in host
  EXPECT_EQ(p.design_parameters,
            (std::vector<std::string>{"R@R_Al", "R@R_Au", "I@R_Al", "I@R_Au"}));
}

TEST(SitePlacement, CandidateNetlistIsPlacedBetweenItsPortsNodes) {
  const Netlist bridge = Netlist::parse(
      "R1 p b 1e8\nR2 p c 2e8\nC5 b c 1e-10\nR3 b q 2e8\nI4 c q 1e6\nport P p q\n", "bridge.net");
  const SitePlacement p = place_at_sites(host(), {"R_Aa"}, bridge);
  const NetlistElement* r1 = p.netlist.find_element("R1_R_Aa");
  const NetlistElement* i4 = p.netlist.find_element("I4_R_Ba");
  ASSERT_TRUE(r1 && i4);
  EXPECT_EQ(r1->node_a, "nA");
  EXPECT_EQ(r1->node_b, "R_Aa_b");
  EXPECT_EQ(i4->node_a, "R_Ba_c");
  EXPECT_EQ(i4->node_b, "nB2");
  EXPECT_EQ(i4->value, 1e6);  // the candidate's values stay
  EXPECT_EQ(p.design_parameters, (std::vector<std::string>{"R1", "R2", "R3", "I4", "C5"}));
  const Netlist two_ports = Netlist::parse("R1 p 0\nR2 q 0\nport P p\nport Q q\n", "two.net");
  EXPECT_THROW(place_at_sites(host(), {"R_Aa"}, two_ports), TopologyError);
}

}  // namespace
}  // namespace hisnet
