#include "enumeration/family.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "enumeration/catalogue.h"

namespace hisnet {
namespace {

std::string key(const std::string& text, FamilyContext c = FamilyContext::Standalone) {
  return family_key(parse_sp_network(text), c).text();
}

TEST(FamilyReduction, SameKindSiblingElementsMerge) {
  EXPECT_EQ(key("R1 + R2"), "R");
  EXPECT_EQ(key("C1 | C2"), "C");
  EXPECT_EQ(key("I1 + I2 + C"), "I + C");
  // R1 | R3 merge; the pair left, R | (R + I), is a Foster/Cauer pair (rule 3).
  EXPECT_EQ(key("R1 | (R2 + I) | R3"), "R1 + (R2 | I)");
}

TEST(FamilyReduction, FosterCauerPairsTakeTheSeriesOrientation) {
  EXPECT_EQ(key("R1 | (R2 + C)"), key("R1 + (R2 | C)"));
  EXPECT_EQ(key("I1 | (I2 + R)"), key("I1 + (I2 | R)"));
  EXPECT_EQ(key("C1 | (C2 + I)"), key("C1 + (C2 | I)"));
  // Congruence: inside a larger network too (the parallel pair flattens into I | ...).
  EXPECT_EQ(key("I | R1 | (R2 + C)"), key("I | (R1 + (R2 | C))"));
  // Not a pair: the series part has a compound or two elements of A's kind.
  EXPECT_EQ(key("R1 | (R2 + (I | C))"), "R1 | (R2 + (I | C))");
  EXPECT_EQ(key("C | (R1 + R2)"), "R | C");           // rule 1 first
  EXPECT_NE(key("R | (I + C)"), key("R + (I | C)"));  // three kinds: N15 and N12 differ
}

TEST(FamilyReduction, MergingRepeatsUpTheTree) {
  // (R2 | R3) becomes one R, which then sits in series with R1.
  EXPECT_EQ(key("R1 + (R2 | R3)"), "R");
  EXPECT_EQ(key("(C + R1 + (R2 | R3)) | I"), "I | (R + C)");
}

TEST(FamilyReduction, CompoundSiblingsNeverMerge) {
  EXPECT_EQ(key("(R1 + C1) | (R2 + C2)"), "(R1 + C1) | (R2 + C2)");
}

TEST(FamilyReduction, StandaloneKeepsSeriesCompliance) {
  EXPECT_EQ(key("R + C"), "R + C");
  EXPECT_EQ(key("C"), "C");
}

TEST(FamilyReduction, SeriesComplianceMergesIntoTheHostCompliance) {
  const auto sc = FamilyContext::SeriesCompliance;
  EXPECT_EQ(key("R + C", sc), "R");
  EXPECT_EQ(key("C + (R | I)", sc), "R | I");
  EXPECT_EQ(key("R + I + C", sc), "R + I");
  EXPECT_EQ(key("C", sc), "short");
  EXPECT_EQ(key("C1 + C2", sc), "short");
  // Only top-level series compliances merge.
  EXPECT_EQ(key("C | (R + I)", sc), "C | (R + I)");
  EXPECT_EQ(key("R | (I + C)", sc), "R | (I + C)");
}

std::map<std::string, std::string> families_of(const Complexity& m, FamilyContext c,
                                               bool labelled = false) {
  EnumerationOptions o;
  o.families = c;
  o.labelled = labelled;
  o.limit = 0;
  std::map<std::string, std::string> out;
  for (const auto& e : list_networks(m, o)) out[e.id] = e.family_id;
  return out;
}

TEST(FamilyClasses, OneEachOfRICInSeriesWithAnAccumulatorGivesTwelveClasses) {
  const auto f = families_of({1, 1, 1}, FamilyContext::SeriesCompliance);
  std::set<std::string> classes;
  for (const auto& [id, fam] : f) classes.insert(fam);
  EXPECT_EQ(classes, (std::set<std::string>{"N1", "N2", "N4", "N5", "N7", "N9", "N11", "N12", "N13",
                                            "N15", "N16", "N17"}));
  EXPECT_EQ(f.at("N3"), "N1");  // C alone: a short, the R → 0 limit of R (marked)
  EXPECT_EQ(f.at("N6"), "N1");
  EXPECT_EQ(f.at("N8"), "N2");
  EXPECT_EQ(f.at("N10"), "N4");
  EXPECT_EQ(f.at("N14"), "N5");
  for (const char* own :
       {"N1", "N2", "N4", "N5", "N7", "N9", "N11", "N12", "N13", "N15", "N16", "N17"}) {
    EXPECT_EQ(f.at(own), own);
  }
}

TEST(FamilyClasses, OnlyTheShortFamilyIsMarkedAsALimit) {
  EnumerationOptions o;
  o.families = FamilyContext::SeriesCompliance;
  for (const auto& e : list_networks({1, 1, 1}, o)) {
    EXPECT_EQ(e.family_by_limit, e.id == "N3") << e.id;
  }
  // Without a resistance the lone compliance is its own family's representative.
  const auto f = families_of({0, 1, 1}, FamilyContext::SeriesCompliance);
  EXPECT_EQ(f.at("N2"), "N2");  // C
}

TEST(FamilyClasses, StandaloneOneEachOfRICHasNoMerges) {
  for (const auto& [id, fam] : families_of({1, 1, 1}, FamilyContext::Standalone)) {
    EXPECT_EQ(id, fam);
  }
}

// Brute force: the representative is the first (lowest-id) network with the same key; a short
// joins the family of R when there is a resistance.
void expect_representative_is_first_member(const Complexity& m, FamilyContext c, bool labelled) {
  EnumerationOptions o;
  o.families = c;
  o.labelled = labelled;
  o.limit = 0;
  const auto list = list_networks(m, o);
  auto text_of = [&](const SpNetwork& n) {
    const std::string t = family_key(n, c).text();
    return t == "short" && m.R > 0 ? std::string("R") : t;
  };
  std::map<std::string, std::string> first;
  for (const auto& e : list) first.emplace(text_of(e.network), e.id);
  for (const auto& e : list) {
    EXPECT_EQ(e.family_id, first.at(text_of(e.network)))
        << m.to_string() << " " << e.id << " " << e.network.to_string();
  }
}

TEST(FamilyClasses, RepresentativeIsTheLowestIdMember) {
  for (bool labelled : {false, true}) {
    for (FamilyContext c : {FamilyContext::Standalone, FamilyContext::SeriesCompliance}) {
      expect_representative_is_first_member({2, 1, 1}, c, labelled);
      expect_representative_is_first_member({1, 2, 2}, c, labelled);
      expect_representative_is_first_member({0, 2, 2}, c, labelled);
    }
  }
  expect_representative_is_first_member({2, 2, 2}, FamilyContext::SeriesCompliance, false);
}

}  // namespace
}  // namespace hisnet
