#include "codegen/float_format.h"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <locale>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tests/support/seeded_rng.h"

namespace hisnet::codegen {
namespace {

// Parses a literal with the locale-independent std::from_chars.
double parse(const std::string& literal) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(literal.data(), literal.data() + literal.size(), value);
  EXPECT_EQ(ec, std::errc()) << literal;
  EXPECT_EQ(end, literal.data() + literal.size()) << literal;
  return value;
}

::testing::AssertionResult round_trips(double v) {
  const std::string literal = format_double(v);
  const double back = parse(literal);
  if (std::bit_cast<std::uint64_t>(back) != std::bit_cast<std::uint64_t>(v)) {
    return ::testing::AssertionFailure() << literal << " parses to a different double";
  }
  if (literal.find_first_of(".e") == std::string::npos) {
    return ::testing::AssertionFailure() << literal << " is not a double literal";
  }
  return ::testing::AssertionSuccess();
}

TEST(FormatDouble, IntegersGetADecimalPoint) {
  EXPECT_EQ(format_double(3.0), "3.0");
  EXPECT_EQ(format_double(-12.0), "-12.0");
  EXPECT_EQ(format_double(0.0), "0.0");
  EXPECT_EQ(format_double(-0.0), "-0.0");
  EXPECT_EQ(format_double(100.0), "100.0");
}

TEST(FormatDouble, UsesTheShortestRoundTripForm) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1e-9), "1e-09");
  EXPECT_EQ(format_double(2.5e300), "2.5e+300");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
}

TEST(FormatDouble, ExtremeValuesRoundTripBitExactly) {
  const double values[] = {1e-9,
                           -1e-9,
                           1e300,
                           -1.7976931348623157e308,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           4.9406564584124654e-320,
                           std::nextafter(1.0, 2.0),
                           std::nextafter(1.0, 0.0),
                           9007199254740993.0,
                           3.7e-10,
                           2.5e8,
                           std::numbers::pi};
  for (double v : values) EXPECT_TRUE(round_trips(v)) << v;
}

TEST(FormatDouble, RandomBitPatternsRoundTrip) {
  const std::uint64_t seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 20000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    ASSERT_TRUE(round_trips(v)) << hisnet::testing::seed_note(seed);
  }
}

// A locale with a decimal comma and digit grouping, built from facets so the test needs no
// installed locales.
struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(FormatDouble, IgnoresTheGlobalLocale) {
  const std::locale saved =
      std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  const std::string literal = format_double(12345.5);
  std::locale::global(saved);
  EXPECT_EQ(literal, "12345.5");
}

TEST(FormatDouble, RejectsNonFiniteValues) {
  EXPECT_THROW(format_double(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(format_double(-std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(format_double(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace hisnet::codegen
