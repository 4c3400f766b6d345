#include "codegen/horner.h"

#include <gtest/gtest.h>

#include "codegen/ir_builder.h"
#include "tests/codegen/codegen_test_support.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::codegen {
namespace {

using GiNaC::ex;
using GiNaC::symbol;

::testing::AssertionResult symbolically_equal(const ex& a, const ex& b) {
  const ex difference = (a - b).expand();
  if (difference.is_zero()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expand(a - b) = " << difference;
}

TEST(Horner, UnivariatePolynomialBecomesTheHornerScheme) {
  symbol x("x");
  const ex p = 1 + x + pow(x, 2) + pow(x, 3);
  const ex h = horner(p, {x});
  EXPECT_TRUE(symbolically_equal(h, p));
  EXPECT_TRUE(h.is_equal(1 + x * (1 + x * (1 + x)))) << h;
}

TEST(Horner, FactorsOutTheSmallestExponent) {
  symbol x("x"), y("y");
  const ex h = horner(pow(x, 3) * y + pow(x, 5), {x, y});
  EXPECT_TRUE(h.is_equal(pow(x, 3) * (y + pow(x, 2)))) << h;
}

TEST(Horner, TiesGoToTheFirstSymbolOfTheOrder) {
  symbol x("x"), y("y");
  const ex p = x * y + x + y;
  EXPECT_TRUE(horner(p, {x, y}).is_equal(x * (1 + y) + y)) << horner(p, {x, y});
  EXPECT_TRUE(horner(p, {y, x}).is_equal(y * (1 + x) + x)) << horner(p, {y, x});
}

TEST(Horner, OtherFactorsStayInTheCoefficients) {
  symbol x("x"), a("a");
  const ex p = a * x + pow(x, 2) / a + 1 / x;
  const ex h = horner(p, {x});
  EXPECT_TRUE(symbolically_equal(h, p));
  EXPECT_TRUE(h.is_equal(x * (a + x / a) + 1 / x)) << h;
}

TEST(Horner, CollectsMonomialsWithEqualExponents) {
  symbol x("x"), a("a"), b("b");
  const ex h = horner(a * x + b * x, {x});
  EXPECT_TRUE(h.is_equal(x * (a + b))) << h;
}

TEST(Horner, RandomPolynomialsStayEqualAndGetCheaper) {
  const std::uint64_t seed = hisnet::testing::test_seed();
  std::vector<symbol> vars;
  for (const char* name : {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"}) {
    vars.emplace_back(name);
  }
  testing::RandomExpressions random(seed, vars);
  for (int trial = 0; trial < 20; ++trial) {
    const ex p = random.polynomial(120, 6).expand();
    const ex h = horner(p, vars);
    ASSERT_TRUE(symbolically_equal(h, p)) << "trial " << trial << hisnet::testing::seed_note(seed);
    EXPECT_LT(stats(lower(vars, {h})).operations, stats(lower(vars, {p})).operations)
        << "trial " << trial << hisnet::testing::seed_note(seed);
  }
}

TEST(Horner, ConstantsAndZeroPassThrough) {
  symbol x("x");
  EXPECT_TRUE(horner(ex(0), {x}).is_zero());
  EXPECT_TRUE(horner(ex(7), {x}).is_equal(7));
  EXPECT_TRUE(horner(x, {x}).is_equal(x));
}

}  // namespace
}  // namespace hisnet::codegen
