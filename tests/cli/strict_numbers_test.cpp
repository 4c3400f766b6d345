#include "cli/strict_numbers.h"

#include <gtest/gtest.h>

#include "cli/network_input.h"
#include "network/errors.h"

namespace hisnet::cli {
namespace {

TEST(StrictDecimal, WholeTokenFiniteDecimalsOnly) {
  EXPECT_EQ(parse_decimal("2.5e8"), 2.5e8);
  EXPECT_EQ(parse_decimal("+1"), 1.0);
  EXPECT_EQ(parse_decimal("-0.25"), -0.25);
  for (const char* bad : {"", "inf", "nan", "-inf", "0x1p3", "1e400", "2e-3x", "1,5", " 1"}) {
    EXPECT_FALSE(parse_decimal(bad).has_value()) << bad;
  }
}

TEST(StrictDecimal, DenormalsAndUnderflowAreRejectedZeroIsNot) {
  EXPECT_EQ(parse_decimal("0"), 0.0);
  EXPECT_EQ(parse_decimal("0e-400"), 0.0);
  EXPECT_EQ(parse_decimal("2.3e-308"), 2.3e-308);  // just above the smallest normal double
  for (const char* bad : {"1e-320", "-4e-310", "1e-400"}) {
    EXPECT_FALSE(parse_decimal(bad).has_value()) << bad;
  }
}

TEST(StrictUnsigned, RejectsNegativeOverflowAndOtherBases) {
  EXPECT_EQ(parse_unsigned("18446744073709551615"), 18446744073709551615ULL);
  for (const char* bad : {"-1", "18446744073709551617", "0x10", "1.0", "1e3", ""}) {
    EXPECT_FALSE(parse_unsigned(bad).has_value()) << bad;
  }
  EXPECT_EQ(parse_unsigned("010"), 10u);  // decimal, not octal
}

TEST(StrictSigned, RangeIsChecked) {
  EXPECT_EQ(require_integer("-3", "--x", -5, 5), -3);
  try {
    require_integer("2.5", "--bode N", 2, 100000);
    FAIL();
  } catch (const ValueError& e) {
    EXPECT_STREQ(e.what(), "--bode N: '2.5' is not an integer in [2, 100000]");
  }
  EXPECT_THROW(require_integer("9223372036854775808", "--x", 0, 10), ValueError);
}

TEST(StrictOptionsOnTheApp, EveryNumericOptionGetsAValidatorWithoutChangingHelp) {
  CLI::App app;
  std::uint64_t seed = 1;
  int threads = 0;
  double height = 0.1;
  CLI::App* sub = app.add_subcommand("run");
  sub->add_option("--seed", seed);
  sub->add_option("--threads", threads);
  sub->add_option("--height", height);
  const std::string help_before = sub->help();
  harden_numeric_options(app);
  EXPECT_EQ(sub->help(), help_before);
  EXPECT_NO_THROW(app.parse("run --seed 7 --threads -2 --height 0.25", false));
  EXPECT_EQ(seed, 7u);
  EXPECT_EQ(threads, -2);
  EXPECT_THROW(app.parse("run --seed -1", false), CLI::ValidationError);
  EXPECT_THROW(app.parse("run --threads 4294967297", false), CLI::ValidationError);
  EXPECT_THROW(app.parse("run --height nan", false), CLI::ValidationError);
}

TEST(Assignments, DuplicatesAreRejectedWithinAndAcrossOptions) {
  EXPECT_THROW(parse_assignments("R=1,R=2"), ValueError);
  EXPECT_THROW(parse_assignment_list({"R=1", "C=1,R=2"}), ValueError);
  try {
    parse_assignments("R=nan", "--values");
    FAIL();
  } catch (const ValueError& e) {
    EXPECT_NE(std::string(e.what()).find("--values R: 'nan'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hisnet::cli
