#include "symbolic/sparse_polynomial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "network/errors.h"
#include "symbolic/sparse_ring.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::symbolic {
namespace {

using hisnet::testing::seed_note;
using hisnet::testing::test_seed;

// A random polynomial in x0..x5 with small integer coefficients, as a GiNaC expression.
GiNaC::ex random_polynomial(std::mt19937_64& rng, SymbolTable& t) {
  std::uniform_int_distribution<int> terms(0, 8), coefficient(-6, 6), variable(0, 5),
      exponent(1, 3), factors(0, 4);
  GiNaC::ex p = 0;
  for (int k = terms(rng); k > 0; --k) {
    GiNaC::ex term = coefficient(rng);
    for (int f = factors(rng); f > 0; --f) {
      term *= GiNaC::pow(t.get("x" + std::to_string(variable(rng))), exponent(rng));
    }
    p += term;
  }
  return p;
}

bool same_polynomial(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

TEST(SparsePolynomial, ArithmeticAgreesWithGinacExpand) {
  const std::uint64_t seed = test_seed();
  std::mt19937_64 rng(seed);
  SymbolTable t;
  SparseRing r(t);
  for (int trial = 0; trial < 200; ++trial) {
    const GiNaC::ex a = random_polynomial(rng, t), b = random_polynomial(rng, t);
    const SparsePolynomial pa = r.from_ex(a), pb = r.from_ex(b);
    EXPECT_TRUE(same_polynomial(r.to_ex(r.add(pa, pb)), a + b))
        << a << " + " << b << seed_note(seed);
    EXPECT_TRUE(same_polynomial(r.to_ex(r.sub(pa, pb)), a - b))
        << a << " - " << b << seed_note(seed);
    EXPECT_TRUE(same_polynomial(r.to_ex(r.mul(pa, pb)), a * b))
        << a << " * " << b << seed_note(seed);
    EXPECT_TRUE(same_polynomial(r.to_ex(r.neg(pa)), -a)) << a << seed_note(seed);
    // A larger product: many like terms meet in the heap and combine or cancel.
    const SparsePolynomial big = r.mul(r.mul(pa, pb), r.add(pa, pb));
    EXPECT_TRUE(same_polynomial(r.to_ex(big), a * b * (a + b)))
        << a << ", " << b << seed_note(seed);
  }
}

TEST(SparsePolynomial, TermsAreSortedAndCanonical) {
  const std::uint64_t seed = test_seed() + 1;
  std::mt19937_64 rng(seed);
  SymbolTable t;
  SparseRing r(t);
  for (int trial = 0; trial < 50; ++trial) {
    const SparsePolynomial a = r.from_ex(random_polynomial(rng, t)),
                           b = r.from_ex(random_polynomial(rng, t)),
                           c = r.from_ex(random_polynomial(rng, t));
    const SparsePolynomial p = r.mul(r.add(a, b), c);
    const auto& terms = p.terms();
    for (size_t k = 0; k < terms.size(); ++k) {
      EXPECT_NE(terms[k].coefficient, 0) << seed_note(seed);
      if (k > 0) {
        EXPECT_TRUE(terms[k - 1].monomial < terms[k].monomial) << seed_note(seed);
      }
    }
    // The same polynomial by another sequence of operations has the same terms, in order.
    EXPECT_EQ(p, r.add(r.mul(c, b), r.mul(a, c))) << seed_note(seed);
    std::vector<SparseTerm> shuffled = terms;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    EXPECT_EQ(SparsePolynomial::from_terms(shuffled), p) << seed_note(seed);
  }
}

TEST(SparsePolynomial, ZeroIsTheEmptyPolynomial) {
  SymbolTable t;
  SparseRing r(t);
  const SparsePolynomial x = r.symbol("x"), y = r.symbol("y");
  EXPECT_TRUE(r.is_zero(r.zero()));
  EXPECT_TRUE(r.is_zero(r.constant(0)));
  EXPECT_TRUE(r.is_zero(r.sub(r.mul(x, y), r.mul(y, x))));
  EXPECT_TRUE(r.is_zero(r.mul(r.zero(), x)));
  EXPECT_FALSE(r.is_zero(r.one()));
  EXPECT_FALSE(r.is_zero(r.sub(x, y)));
  EXPECT_EQ(r.add(x, r.neg(x)).size(), 0u);
  EXPECT_TRUE(r.to_ex(r.zero()).is_zero());
  EXPECT_EQ(r.to_ex(r.constant(-7)), GiNaC::ex(-7));
}

TEST(SparsePolynomial, MonomialsHoldExponentsUpTo127) {
  const SparseMonomial m = SparseMonomial::variable(0, 3) * SparseMonomial::variable(31, 127) *
                           SparseMonomial::variable(9, 1) * SparseMonomial::variable(9, 4);
  EXPECT_EQ(m.exponent(0), 3);
  EXPECT_EQ(m.exponent(9), 5);
  EXPECT_EQ(m.exponent(31), 127);
  EXPECT_EQ(m.exponent(1), 0);
  EXPECT_EQ(m.total_degree(), 135);
  EXPECT_TRUE(SparseMonomial().is_one());
  // Lexicographic, variable 0 first: x0 > x1^5 > x1 > 1.
  EXPECT_TRUE(SparseMonomial::variable(1, 5) < SparseMonomial::variable(0, 1));
  EXPECT_TRUE(SparseMonomial::variable(1, 1) < SparseMonomial::variable(1, 5));
  EXPECT_TRUE(SparseMonomial() < SparseMonomial::variable(31, 1));
}

TEST(SparsePolynomial, ExponentOverflowThrows) {
  EXPECT_THROW((void)SparseMonomial::variable(3, 128), SparseOverflowError);
  const SparseMonomial x127 = SparseMonomial::variable(3, 127), x1 = SparseMonomial::variable(3, 1);
  EXPECT_THROW((void)(x127 * x1), SparseOverflowError);
  const SparseMonomial x64 = SparseMonomial::variable(8, 64);
  EXPECT_THROW((void)(x64 * x64), SparseOverflowError);
  const SparsePolynomial p = SparsePolynomial::monomial(x127, 1) + SparsePolynomial::constant(1);
  EXPECT_THROW((void)(p * SparsePolynomial::variable(3)), SparseOverflowError);
}

TEST(SparsePolynomial, CoefficientOverflowThrows) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  const SparsePolynomial big = SparsePolynomial::constant(kMax),
                         one = SparsePolynomial::constant(1);
  EXPECT_THROW((void)(big + one), SparseOverflowError);
  EXPECT_THROW((void)(-big - SparsePolynomial::constant(2)), SparseOverflowError);
  EXPECT_THROW((void)(-SparsePolynomial::constant(kMin)), SparseOverflowError);
  const SparsePolynomial x = SparsePolynomial::variable(0);
  const SparsePolynomial a = SparsePolynomial::constant(std::int64_t{1} << 40) * (x + one);
  EXPECT_THROW((void)(a * a), SparseOverflowError);
  // Overflow while like terms accumulate: (2^62 x + 2^62)(x + 1) has 2·2^62 at x.
  const SparsePolynomial c = SparsePolynomial::constant(std::int64_t{1} << 62) * (x + one);
  EXPECT_THROW((void)(c * (x + one)), SparseOverflowError);
  EXPECT_EQ(big + SparsePolynomial::constant(-1), SparsePolynomial::constant(kMax - 1));
}

TEST(SparseRing, ConversionRoundTrips) {
  const std::uint64_t seed = test_seed() + 2;
  std::mt19937_64 rng(seed);
  SymbolTable t;
  SparseRing r(t);
  for (int trial = 0; trial < 50; ++trial) {
    const GiNaC::ex e = random_polynomial(rng, t);
    const SparsePolynomial p = r.from_ex(e);
    const GiNaC::ex back = r.to_ex(p);
    EXPECT_TRUE(same_polynomial(back, e)) << e << seed_note(seed);
    EXPECT_EQ(r.from_ex(back), p) << e << seed_note(seed);
    EXPECT_TRUE(back.is_equal(back.expand())) << back << seed_note(seed);  // already expanded
  }
  // Unexpanded input is expanded exactly.
  const GiNaC::ex x = t.get("x0"), y = t.get("x1");
  const GiNaC::ex e = GiNaC::pow(x + 2 * y - 1, 3) * (x - y) - 5;
  EXPECT_TRUE(same_polynomial(r.to_ex(r.from_ex(e)), e));
}

TEST(SparseRing, NotRepresentableInputThrows) {
  SymbolTable t;
  SparseRing r(t);
  const GiNaC::ex x = t.get("x");
  EXPECT_THROW((void)r.from_ex(GiNaC::numeric(1, 2) * x), SparseNotRepresentableError);
  EXPECT_THROW((void)r.from_ex(1 / x), SparseNotRepresentableError);
  EXPECT_THROW((void)r.from_ex(GiNaC::sin(x)), SparseNotRepresentableError);
  EXPECT_THROW((void)r.from_ex(GiNaC::sqrt(x)), SparseNotRepresentableError);
  EXPECT_THROW((void)r.from_ex(t.s() * x), SparseNotRepresentableError);
  EXPECT_THROW((void)r.from_ex(GiNaC::pow(GiNaC::numeric(2), 70) * x), SparseNotRepresentableError);
  const GiNaC::symbol stranger("x");  // same name, another symbol
  EXPECT_THROW((void)r.from_ex(stranger + 1), SparseNotRepresentableError);
}

TEST(SparseRing, AtMost32Variables) {
  SymbolTable t;
  SparseRing r(t);
  SparsePolynomial sum;
  for (int k = 0; k < SparseMonomial::kMaxVariables; ++k) {
    sum = r.add(sum, r.symbol("v" + std::to_string(k)));
  }
  EXPECT_EQ(sum.size(), 32u);
  EXPECT_EQ(r.variables().size(), 32u);
  EXPECT_THROW((void)r.symbol("one_too_many"), SparseNotRepresentableError);
  GiNaC::ex expected = 0;
  for (int k = 0; k < 32; ++k) expected += t.get("v" + std::to_string(k));
  EXPECT_TRUE(same_polynomial(r.to_ex(sum), expected));
}

}  // namespace
}  // namespace hisnet::symbolic
