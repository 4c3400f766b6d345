// The port operator H = s Z of a pipeline over one common denominator
// (symbolic/pipeline_operator.h): the benchmark pipeline's closed form, lowest terms, the factor
// s cancelled against a compliance to the reference, and no dependence on reciprocity.
#include "symbolic/pipeline_operator.h"

#include <gtest/gtest.h>

namespace hisnet::symbolic {
namespace {

// Pipeline A of specs/hosts/his_single_axle.net.
constexpr const char* kPipelineA =
    "R_Au a1 nA R_u\nR_Al a2 nA R_l\nR_Aa nA nA2 R_a\nC_A nA2 0 C_A\nport A1 a1\nport A2 a2\n";

TEST(PipelineOperator, BenchmarkPipelineIsSDiagPlusTheBranchOverC_A) {
  SymbolTable t;
  const auto h = pipeline_operator(Netlist::parse(kPipelineA, "a.net"), t);
  const GiNaC::ex s = t.s(), Ru = t.get("R_u"), Rl = t.get("R_l"), Ra = t.get("R_a"),
                  CA = t.get("C_A");
  // H = s diag(R_u, R_l) + (s R_a + 1/C_A) 1 1^T over den = C_A: s cancelled against C_A s.
  EXPECT_EQ(h.deg_den(), 0);
  EXPECT_TRUE((h.den.to_ex(s) - CA).expand().is_zero()) << h.den.to_ex(s);
  EXPECT_TRUE((h.num[0][0].to_ex(s) - (CA * s * (Ru + Ra) + 1)).expand().is_zero());
  EXPECT_TRUE((h.num[1][1].to_ex(s) - (CA * s * (Rl + Ra) + 1)).expand().is_zero());
  EXPECT_TRUE((h.num[0][1].to_ex(s) - (CA * s * Ra + 1)).expand().is_zero());
  EXPECT_TRUE((h.num[1][0].to_ex(s) - h.num[0][1].to_ex(s)).expand().is_zero());
  EXPECT_EQ(h.deg_num(), 1);
}

// A bridge with an inertance to the reference: den(0) != 0, so H = s Z keeps its factor s.
constexpr const char* kBridge =
    "R1 a m\nR2 b m\nR3 a k\nR4 b k\nC5 m k\nI6 k 0\nport left_upper a\nport right_lower b\n";

TEST(PipelineOperator, CommonDenominatorIsInLowestTerms) {
  SymbolTable t;
  const auto h = pipeline_operator(Netlist::parse(kBridge, "bridge.net"), t);
  const GiNaC::ex s = t.s();
  GiNaC::ex g = h.den.to_ex(s);
  for (const auto& row : h.num) {
    for (const auto& n : row) g = GiNaC::gcd(g, n.to_ex(s).expand());
  }
  EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(g)) << g;
  // No compliance to the reference: Z is finite at s = 0 and H(0) = 0.
  EXPECT_FALSE(h.den.coefficient(0).is_zero());
  for (const auto& row : h.num) {
    for (const auto& n : row) EXPECT_TRUE(n.coefficient(0).is_zero());
  }
}

TEST(PipelineOperator, EveryEntryDerivedOnItsOwnGivesTheSameOperator) {
  SymbolTable t;
  const Netlist n = Netlist::parse(kBridge, "bridge.net");
  const auto a = pipeline_operator(n, t);
  const auto b = pipeline_operator(n, t, {.use_reciprocity = false});
  const GiNaC::ex s = t.s();
  EXPECT_TRUE((a.den.to_ex(s) - b.den.to_ex(s)).expand().is_zero());
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_TRUE((a.num[i][j].to_ex(s) - b.num[i][j].to_ex(s)).expand().is_zero()) << i << j;
    }
  }
}

}  // namespace
}  // namespace hisnet::symbolic
