#include "symbolic/nodal_analysis.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "network/errors.h"
#include "tests/support/random_networks.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::symbolic {
namespace {

TEST(BenchmarkPipeline, ImpedanceMatrixIsValvesPlusSharedBranch) {
  // docs/MODEL.md §3.2: Z_A = [[R_u + Z_b, Z_b], [Z_b, R_l + Z_b]], Z_b = R_a + 1/(C_A s).
  const Netlist net = Netlist::parse(
      "R_Au A1 nA R_u\nR_Al A2 nA R_l\nR_Aa nA nC R_a\nC_A nC 0\nport A1 A1\nport A2 A2\n",
      "pipeline");
  SymbolTable t;
  const ImpedanceMatrix z = nodal_impedance(net, t);
  const GiNaC::ex s = t.s(), Ru = t.get("R_u"), Rl = t.get("R_l"), Ra = t.get("R_a"),
                  CA = t.get("C_A");
  const GiNaC::ex Zb = Ra + 1 / (CA * s);
  const GiNaC::ex expected[2][2] = {{Ru + Zb, Zb}, {Zb, Rl + Zb}};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_TRUE(GiNaC::normal(z.Z[i][j].to_ex() - expected[i][j]).is_zero()) << i << j;
    }
  }
  EXPECT_EQ(z.ports, (std::vector<std::string>{"A1", "A2"}));
  EXPECT_EQ(z.parameters, (std::vector<std::string>{"R_a", "R_l", "R_u", "C_A"}));
}

TEST(Reciprocity, RandomMultiPortNetworksHaveSymmetricZ) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 12; ++trial) {
    const Netlist net = hisnet::testing::random_multiport(rng, 3, 6, 2 + trial % 2);
    SymbolTable t;
    const ImpedanceMatrix z = nodal_impedance(net, t, {.use_reciprocity = false});
    for (size_t i = 0; i < z.ports.size(); ++i) {
      for (size_t j = i + 1; j < z.ports.size(); ++j) {
        EXPECT_TRUE(equivalent(z.Z[i][j], z.Z[j][i]))
            << net.to_text() << hisnet::testing::seed_note(seed);
      }
    }
  }
}

TEST(Passivity, RealPartOfZAtJOmegaIsPositiveSemidefinite) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> logu(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const Netlist net = hisnet::testing::random_multiport(rng, 3, 7, 2);
    SymbolTable t;
    const ImpedanceMatrix z = nodal_impedance(net, t);
    std::map<std::string, double> values;
    for (const auto& p : z.parameters) values[p] = std::pow(10.0, logu(rng));
    for (double w : {0.1, 1.0, 7.0, 50.0}) {
      Eigen::Matrix2cd m;
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) m(i, j) = evaluate(z.Z[i][j], t, values, {0, w});
      }
      const Eigen::Matrix2cd herm = 0.5 * (m + m.adjoint());
      const double lmin =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd>(herm).eigenvalues().minCoeff();
      EXPECT_GE(lmin, -1e-9 * herm.norm())
          << net.to_text() << " w=" << w << hisnet::testing::seed_note(seed);
    }
  }
}

TEST(FloatingParts, PortBetweenTwoNodesOfAnUngroundedPart) {
  // A part without the reference is referred to one of its own nodes: Z = R1 | (R2 + R3).
  const Netlist net = Netlist::parse("R1 a b\nR2 a c\nR3 c b\nport P a b\n", "floating");
  SymbolTable t;
  const ImpedanceMatrix z = nodal_impedance(net, t);
  const GiNaC::ex r1 = t.get("R1"), r2 = t.get("R2"), r3 = t.get("R3");
  EXPECT_TRUE(GiNaC::normal(z.Z[0][0].to_ex() - r1 * (r2 + r3) / (r1 + r2 + r3)).is_zero());
}

TEST(ShortAndOpen, ElementRemovedOrMergedMatchesLimit) {
  // Open: removing C from R | C gives R; short: merging I's nodes in R + I gives R.
  SymbolTable t;
  const ImpedanceMatrix rc = nodal_impedance(Netlist::parse("R a 0\nC a 0\nport P a\n"), t);
  const RationalLimit open = limit(rc.Z[0][0], t.get("C"), ValueLimit::Zero);
  ASSERT_EQ(open.kind, RationalLimit::Kind::Finite);
  EXPECT_TRUE(equivalent(open.value, {t.get("R"), 1}));
  const ImpedanceMatrix ri = nodal_impedance(Netlist::parse("R a b\nI b 0\nport P a\n"), t);
  const RationalLimit shorted = limit(ri.Z[0][0], t.get("I"), ValueLimit::Zero);
  EXPECT_TRUE(equivalent(shorted.value, {t.get("R"), 1}));
  EXPECT_EQ(limit(ri.Z[0][0], t.get("I"), ValueLimit::Infinity).kind,
            RationalLimit::Kind::Infinite);
}

}  // namespace
}  // namespace hisnet::symbolic
