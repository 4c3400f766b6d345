#include "enumeration/complexity.h"

#include <gtest/gtest.h>

#include "network/errors.h"

namespace hisnet {
namespace {

TEST(ComplexitySpec, ParsesCountsPerKind) {
  EXPECT_EQ(parse_complexity("R=1,I=1,C=1"), (Complexity{1, 1, 1}));
  EXPECT_EQ(parse_complexity(" C = 3 , R=2 "), (Complexity{2, 0, 3}));
}

TEST(ComplexitySpec, MissingKindsAreZero) {
  EXPECT_EQ(parse_complexity("R=2,C=1"), (Complexity{2, 0, 1}));
  EXPECT_EQ(parse_complexity("I=4"), (Complexity{0, 4, 0}));
}

TEST(ComplexitySpec, PrintsCanonicallyWithoutZeroKinds) {
  EXPECT_EQ(parse_complexity("C=1,R=2").to_string(), "R=2,C=1");
  EXPECT_EQ(parse_complexity("R=0,I=1").to_string(), "I=1");
}

int error_column(const std::string& text) {
  try {
    parse_complexity(text);
  } catch (const ParseError& e) {
    return e.column();
  }
  return -1;
}

TEST(ComplexitySpec, MalformedTextReportsTheColumn) {
  EXPECT_EQ(error_column("R1,I=1"), 2);   // '=' expected after R
  EXPECT_EQ(error_column("R=1;I=1"), 4);  // ';' is not a separator
  EXPECT_EQ(error_column("R=1,"), 5);     // nothing after ','
  EXPECT_EQ(error_column(""), 1);
}

TEST(ComplexitySpec, NegativeOrNonIntegerCountsAreRejected) {
  EXPECT_EQ(error_column("R=-1"), 3);
  EXPECT_EQ(error_column("R=1.5"), 3);
  EXPECT_EQ(error_column("R=x"), 3);
  EXPECT_EQ(error_column("R="), 3);
  EXPECT_THROW(parse_complexity("R=99999999999"), ParseError);
}

TEST(ComplexitySpec, UnknownKindLettersAreRejectedWithTheLetter) {
  try {
    parse_complexity("R=1,L=1");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.column(), 5);
    EXPECT_NE(std::string(e.what()).find("unknown element kind 'L'"), std::string::npos)
        << e.what();
  }
}

TEST(ComplexitySpec, RepeatedKindIsRejected) { EXPECT_EQ(error_column("R=1,R=2"), 5); }

TEST(ComplexitySpec, AllZeroIsAValueError) {
  EXPECT_THROW(parse_complexity("R=0,I=0"), ValueError);
  EXPECT_THROW(parse_complexity("R=0,I=0"), ValueError);
}

TEST(ComplexitySpec, CountsPastTheCapAreRejectedWithTheRange) {
  // Was: 2147483647 + 2147483647 + 2 wrapped to 0, "every element count is zero".
  try {
    parse_complexity("R=2147483647,I=2147483647,C=2", "--elements");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("too large: '2147483647'; allowed range [0, 1000]"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(parse_complexity("R=1000").R, kMaxElementCount);
  EXPECT_THROW(parse_complexity("R=1001"), ParseError);
}

TEST(ComplexitySpec, TotalDoesNotOverflow) {
  const Complexity c{2147483647, 2147483647, 2};
  EXPECT_EQ(c.total(), 4294967296LL);
}

TEST(ComplexitySpec, ContentOfANetwork) {
  EXPECT_EQ(complexity_of(parse_sp_network("R1 + (R2 | C)")), (Complexity{2, 0, 1}));
  EXPECT_TRUE(fits_within({1, 0, 1}, {1, 1, 1}));
  EXPECT_FALSE(fits_within({2, 0, 0}, {1, 1, 1}));
}

}  // namespace
}  // namespace hisnet
