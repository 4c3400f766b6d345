#include "cli/network_input.h"

#include <gtest/gtest.h>

#include "network/errors.h"

namespace hisnet::cli {
namespace {

TEST(ComplexArgument, AcceptsCommonSpellings) {
  EXPECT_EQ(parse_complex("0+9.42j"), std::complex<double>(0, 9.42));
  EXPECT_EQ(parse_complex("9.42j"), std::complex<double>(0, 9.42));
  EXPECT_EQ(parse_complex("-1.5"), std::complex<double>(-1.5, 0));
  EXPECT_EQ(parse_complex("2-3i"), std::complex<double>(2, -3));
  EXPECT_EQ(parse_complex("1e-3-2e+2j"), std::complex<double>(1e-3, -2e2));
  EXPECT_EQ(parse_complex("j"), std::complex<double>(0, 1));
}

TEST(ComplexArgument, RejectsGarbage) {
  for (const char* t : {"", "abc", "1+j2", "1++2j", "nanj"}) {
    EXPECT_THROW(parse_complex(t), ValueError) << t;
  }
}

TEST(Assignments, ParsesCommaSeparatedPairs) {
  const auto m = parse_assignments("R=1e8,C=2.5e-10");
  EXPECT_EQ(m.at("R"), 1e8);
  EXPECT_EQ(m.at("C"), 2.5e-10);
  EXPECT_THROW(parse_assignments("R"), ValueError);
  EXPECT_THROW(parse_assignments("R=abc"), ValueError);
}

}  // namespace
}  // namespace hisnet::cli
