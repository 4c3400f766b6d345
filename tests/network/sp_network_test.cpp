#include "network/sp_network.h"

#include <gtest/gtest.h>

#include "network/errors.h"

namespace hisnet {
namespace {

std::string canon(const std::string& text) { return parse_sp_network(text).to_string(); }

TEST(SpCanonicalForm, OperandsAreSortedRThenIThenC) {
  EXPECT_EQ(canon("C + I + R"), "R + I + C");
  EXPECT_EQ(canon("C | R | I"), "R | I | C");
}

TEST(SpCanonicalForm, NestedSameOperatorIsFlattened) {
  EXPECT_EQ(canon("(R + I) + C"), "R + I + C");
  EXPECT_EQ(canon("R | (I | C)"), "R | I | C");
  EXPECT_EQ(canon("((R))"), "R");
}

TEST(SpCanonicalForm, ElementsComeBeforeCompounds) {
  EXPECT_EQ(canon("(I | C) + R"), "R + (I | C)");
  EXPECT_EQ(canon("(I + R) | C"), "C | (R + I)");
}

TEST(SpCanonicalForm, EqualStructuresCompareEqual) {
  EXPECT_EQ(parse_sp_network("(C | I) + R"), parse_sp_network("R + (I | C)"));
  EXPECT_NE(parse_sp_network("R + (I | C)"), parse_sp_network("I + (R | C)"));
  EXPECT_EQ(canon("R2 + R10 + R1"), "R1 + R2 + R10");
}

TEST(SpCanonicalForm, PrintedFormParsesBackToItself) {
  for (const char* t :
       {"R + (I | C)", "C | (R + I)", "R1 | R2 | C", "(R1 + C) | (R2 + I)", "R + (I | (C + R2))"}) {
    const SpNetwork n = parse_sp_network(t);
    EXPECT_EQ(parse_sp_network(n.to_string()), n) << t;
    EXPECT_EQ(parse_sp_network(n.to_string()).to_string(), n.to_string()) << t;
  }
}

TEST(SpCanonicalForm, AlternativeParallelSpellingsAreAccepted) {
  EXPECT_EQ(canon("R || C"), "R | C");
  EXPECT_EQ(canon("R \xE2\x80\x96 C"), "R | C");
}

TEST(SpNetworkCounts, SizeAndKindCounts) {
  const SpNetwork n = parse_sp_network("R1 + (I | C) + R2");
  EXPECT_EQ(n.size(), 4);
  EXPECT_EQ(n.kind_counts(), (std::array<int, 3>{2, 1, 1}));
  EXPECT_EQ(n.element_names(), (std::vector<std::string>{"R1", "R2", "I", "C"}));
}

void expect_parse_error(const std::string& text, int column, const std::string& fragment) {
  try {
    parse_sp_network(text);
    FAIL() << "expected a ParseError for '" << text << "'";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 1) << text;
    EXPECT_EQ(e.column(), column) << text << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SpParseErrors, UnknownElementLetterNamesTheColumn) {
  expect_parse_error("R + L1", 5, "unknown element kind 'L'");
}
TEST(SpParseErrors, DuplicateElementIsRejected) {
  expect_parse_error("R + (C | R)", 10, "duplicate element name 'R'");
}
TEST(SpParseErrors, MixedOperatorsNeedParentheses) {
  expect_parse_error("R + I | C", 7, "ambiguous");
}
TEST(SpParseErrors, MissingClosingParenthesis) {
  expect_parse_error("R + (I | C", 11, "missing ')'");
}
TEST(SpParseErrors, UnmatchedClosingParenthesis) { expect_parse_error("R + I)", 6, "unmatched"); }
TEST(SpParseErrors, EmptyInput) { expect_parse_error("", 1, "empty"); }
TEST(SpParseErrors, DanglingOperator) { expect_parse_error("R +", 4, "ends early"); }
TEST(SpParseErrors, StrayCharacter) { expect_parse_error("R + $", 5, "unexpected '$'"); }

TEST(SpLimits, ResistanceToZeroShortsItOut) {
  const auto r = limit(parse_sp_network("R + (I | C)"), "R", ValueLimit::Zero);
  ASSERT_EQ(r.kind, LimitedNetwork::Kind::Network);
  EXPECT_EQ(r.network->to_string(), "I | C");
}

TEST(SpLimits, CompliancesLimitsAreReversed) {
  // C → 0 is an open circuit, C → ∞ a short.
  const SpNetwork n = parse_sp_network("R | (I + C)");
  EXPECT_EQ(limit(n, "C", ValueLimit::Zero).network->to_string(), "R");
  EXPECT_EQ(limit(n, "C", ValueLimit::Infinity).network->to_string(), "R | I");
}

TEST(SpLimits, ShortInParallelShortsTheGroup) {
  const auto r = limit(parse_sp_network("R | I"), "I", ValueLimit::Zero);
  EXPECT_EQ(r.kind, LimitedNetwork::Kind::Short);
}

TEST(SpLimits, OpenInSeriesOpensTheChain) {
  const auto r = limit(parse_sp_network("R + I"), "R", ValueLimit::Infinity);
  EXPECT_EQ(r.kind, LimitedNetwork::Kind::Open);
}

TEST(SpLimits, UnknownElementIsAnError) {
  EXPECT_THROW(limit(parse_sp_network("R + I"), "C", ValueLimit::Zero), ValueError);
}

}  // namespace
}  // namespace hisnet
