#include "symbolic/sp_impedance.h"

#include <gtest/gtest.h>

#include "network/errors.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/polynomial_form.h"
#include "tests/support/random_networks.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::symbolic {
namespace {

RationalFunction z_of(const std::string& text, SymbolTable& t) {
  return sp_impedance(parse_sp_network(text), t);
}

TEST(ElementLaws, ImpedancesOfROneICAreRIsAndInverseCs) {
  SymbolTable t;
  const GiNaC::ex s = t.s();
  EXPECT_TRUE(equivalent(z_of("R", t), {t.get("R"), 1}));
  EXPECT_TRUE(equivalent(z_of("I", t), {t.get("I") * s, 1}));
  EXPECT_TRUE(equivalent(z_of("C", t), {1, t.get("C") * s}));
}

TEST(SeriesParallel, SeriesImpedancesAddAndParallelAdmittancesAdd) {
  SymbolTable t;
  const GiNaC::ex R = t.get("R"), I = t.get("I"), C = t.get("C"), s = t.s();
  // docs/MODEL.md §7 table, N12 and N17.
  EXPECT_TRUE(
      equivalent(z_of("R + (I | C)", t), {R * I * C * s * s + I * s + R, I * C * s * s + 1}));
  EXPECT_TRUE(equivalent(z_of("C | (R + I)", t), {R + I * s, I * C * s * s + R * C * s + 1}));
}

TEST(SeriesParallel, NumeratorAndDenominatorAreCoprime) {
  SymbolTable t;
  // 1/(C1 s) + 1/(C2 s): the naive form carries a spurious factor s.
  const RationalFunction z = z_of("C1 + C2", t);
  EXPECT_EQ(GiNaC::gcd(z.num, z.den), 1);
  EXPECT_EQ(z.den.degree(t.s()), 1);
}

TEST(SeriesParallel, NodalAnalysisAgreesOnTwoHundredRandomNetworks) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 7)(rng);
    const SpNetwork net = hisnet::testing::random_sp_network(rng, n);
    SymbolTable t;
    const RationalFunction a = sp_impedance(net, t);
    const ImpedanceMatrix b = nodal_impedance(Netlist::from_sp_network(net), t);
    ASSERT_TRUE(equivalent(a, b.Z[0][0]))
        << net.to_string() << " trial " << trial << hisnet::testing::seed_note(seed);
    // Canonical scaling: equal functions have identical numerator and denominator.
    ASSERT_TRUE((a.num - b.Z[0][0].num).expand().is_zero()) << net.to_string();
    ASSERT_TRUE((a.den - b.Z[0][0].den).expand().is_zero()) << net.to_string();
  }
}

TEST(Limits, RationalLimitMatchesStructuralShortAndOpen) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 60; ++trial) {
    const SpNetwork net = hisnet::testing::random_sp_network(rng, 4);
    const auto names = net.element_names();
    const std::string victim = names[std::uniform_int_distribution<size_t>(0, 3)(rng)];
    const ValueLimit to =
        std::bernoulli_distribution(0.5)(rng) ? ValueLimit::Zero : ValueLimit::Infinity;
    SymbolTable t;
    const RationalLimit algebraic = limit(sp_impedance(net, t), t.get(victim), to);
    const LimitedNetwork structural = limit(net, victim, to);
    const std::string where = net.to_string() + " with " + victim +
                              (to == ValueLimit::Zero ? " -> 0" : " -> inf") +
                              hisnet::testing::seed_note(seed);
    switch (structural.kind) {
      case LimitedNetwork::Kind::Open:
        EXPECT_EQ(algebraic.kind, RationalLimit::Kind::Infinite) << where;
        break;
      case LimitedNetwork::Kind::Short:
        ASSERT_EQ(algebraic.kind, RationalLimit::Kind::Finite) << where;
        EXPECT_TRUE(algebraic.value.num.is_zero()) << where;
        break;
      case LimitedNetwork::Kind::Network:
        ASSERT_EQ(algebraic.kind, RationalLimit::Kind::Finite) << where;
        EXPECT_TRUE(equivalent(algebraic.value, sp_impedance(*structural.network, t))) << where;
        break;
    }
  }
}

TEST(Evaluation, ValueAtComplexFrequency) {
  SymbolTable t;
  const RationalFunction z = z_of("R + (I | C)", t);
  const std::complex<double> s(0, 9.42);
  const auto v = evaluate(z, t, {{"R", 1.0}, {"I", 2.0}, {"C", 3.0}}, s);
  const std::complex<double> expected = 1.0 + 1.0 / (1.0 / (2.0 * s) + 3.0 * s);
  EXPECT_NEAR(std::abs(v - expected), 0.0, 1e-12);
}

TEST(Evaluation, MissingValueIsNamed) {
  SymbolTable t;
  try {
    evaluate(z_of("R + C", t), t, {{"R", 1.0}}, {0, 1});
    FAIL();
  } catch (const ValueError& e) {
    EXPECT_NE(std::string(e.what()).find("'C' has no value"), std::string::npos);
  }
}

TEST(Evaluation, PoleIsASingularError) {
  SymbolTable t;
  EXPECT_THROW(evaluate(z_of("C", t), t, {{"C", 1.0}}, {0, 0}), SingularNetworkError);
}

}  // namespace
}  // namespace hisnet::symbolic
