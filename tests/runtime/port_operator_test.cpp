// The port operator's checks, evaluation, split and benchmark form (runtime/vehicle/port_split.h).

#include <gtest/gtest.h>

#include <complex>
#include <random>
#include <string>

#include "runtime/errors.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/port_split.h"
#include "tests/runtime/port_model_test_support.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

using testing::random_test_point;

PortOperator two_port(std::vector<double> den, std::vector<std::vector<double>> num) {
  return PortOperator{{Chamber::LeftUpper, Chamber::RightLower}, std::move(den), std::move(num)};
}

std::string message_of(const PortOperator& h) {
  try {
    validate_port_operator(h, "pipeline A");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(PortOperator, BenchmarkFormIsValveDiagonalPlusBranchOnEveryEntry) {
  const VehicleParameters p = VehicleParameters::defaults();
  const BranchOperator G = benchmark_branch(p);
  for (const char X : {'A', 'B'}) {
    const PortOperator h = port_operator_from_branch(p, G, X);
    ASSERT_EQ(h.ports(), 2);
    EXPECT_EQ(h.chambers[0], X == 'A' ? Chamber::LeftUpper : Chamber::LeftLower);
    EXPECT_EQ(h.chambers[1], X == 'A' ? Chamber::RightLower : Chamber::RightUpper);
    const double valve[2] = {X == 'A' ? p.R_u : p.R_l, X == 'A' ? p.R_l : p.R_u};
    const std::complex<double> s(0.3, 7.0);
    const Eigen::MatrixXcd H = evaluate_port_operator(h, s);
    const std::complex<double> g = evaluate_branch(G, s);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        const std::complex<double> expected = g + (i == j ? valve[i] * s : 0.0);
        EXPECT_LE(std::abs(H(i, j) - expected), 1e-14 * std::abs(expected)) << X << i << j;
      }
    }
  }
}

TEST(PortOperator, SplitReproducesTheOperatorAndHasAStrictlyProperRemainder) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  // deg den 3, deg num up to 5 (excess 2), symmetric.
  const std::vector<double> den{u(rng), u(rng), u(rng), u(rng)};
  const std::vector<double> n01{u(rng), u(rng), u(rng), u(rng), u(rng)};
  const PortOperator h =
      two_port(den, {{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)}, n01, n01, {u(rng), u(rng)}});
  const PortSplit split = split_port_operator(h, "pipeline A");
  EXPECT_EQ(split.order(), 3);
  EXPECT_EQ(split.remainder.cols(), 6);
  EXPECT_EQ(split.M2(1, 1), 0.0);  // deg num_11 = 1 < deg den: no polynomial part
  EXPECT_EQ(split.M1(1, 1), 0.0);
  EXPECT_EQ(split.M0(1, 1), 0.0);
  EXPECT_NE(split.M2(0, 0), 0.0);
  EXPECT_EQ(split.M2(0, 1), 0.0);  // deg num_01 = 4: M1, M0 only
  EXPECT_NE(split.M1(0, 1), 0.0);
  for (int point = 0; point < 10; ++point) {
    const std::complex<double> s = random_test_point(rng);
    const Eigen::MatrixXcd direct = evaluate_port_operator(h, s);
    const Eigen::MatrixXcd parts = split.M2 * s * s + split.M1 * s +
                                   split.M0.cast<std::complex<double>>() +
                                   evaluate_port_remainder(split, s);
    EXPECT_LE((parts - direct).norm(), 1e-12 * direct.norm()) << testing::seed_note(seed);
    // Strictly proper: s R(s) stays bounded as |s| grows.
  }
  const Eigen::MatrixXcd far = evaluate_port_remainder(split, std::complex<double>(0.0, 1e6));
  EXPECT_LE(far.norm(), 1e-5 * split.remainder.norm());
}

TEST(PortOperator, TrailingZerosOfTheDenominatorAreZeroPadding) {
  const PortOperator padded =
      two_port({2.0, 1.0, 0.0}, {{1.0, 3.0}, {1.0}, {1.0}, {4.0, 0.0, 0.0}});
  const PortSplit split = split_port_operator(padded, "pipeline A");
  EXPECT_EQ(split.order(), 1);
  EXPECT_DOUBLE_EQ(split.M0(0, 0), 3.0);  // (3 s + 1)/(s + 2) = 3 - 5/(s + 2)
  EXPECT_DOUBLE_EQ(split.remainder(0, 0), -5.0);
}

TEST(PortOperator, RejectsANonSymmetricNumeratorNamingTheEntries) {
  const std::string m = message_of(two_port({1.0}, {{1.0, 2.0}, {1.0, 2.0}, {1.0, 2.5}, {3.0}}));
  EXPECT_NE(m.find("pipeline A: H[0][1] and H[1][0] differ at s^1"), std::string::npos) << m;
  // Rounding-level differences are accepted.
  EXPECT_EQ(message_of(two_port({1.0}, {{1.0}, {1.0, 2.0}, {1.0, 2.0 * (1 + 1e-14)}, {3.0}})), "");
}

// More than four ports is reported as the port count (a half-car pipeline must then repeat a
// chamber, but the count is the first thing wrong), by the check and by the split alike.
TEST(PortOperator, RejectsMoreThanFourPortsByTheirCount) {
  PortOperator h;
  h.chambers = {Chamber::LeftUpper, Chamber::LeftLower, Chamber::RightUpper, Chamber::RightLower,
                Chamber::LeftUpper};
  h.den = {1.0};
  h.num.assign(25, {1.0});
  for (const bool split : {false, true}) {
    try {
      if (split) {
        (void)split_port_operator(h, "pipeline A");
      } else {
        validate_port_operator(h, "pipeline A");
      }
      FAIL();
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("5 ports (a pipeline has 1 to 4)"), std::string::npos)
          << e.what();
    }
  }
}

TEST(PortOperator, RejectsADegreeExcessAboveTwo) {
  const std::string m =
      message_of(two_port({1.0, 1.0}, {{1.0}, {1.0}, {1.0}, {1.0, 1.0, 1.0, 1.0, 1.0}}));
  EXPECT_NE(m.find("pipeline A: H[1][1] has deg num = 4 > deg den + 2 = 3"), std::string::npos)
      << m;
}

TEST(PortOperator, RejectsAZeroDenominatorNonFiniteCoefficientsAndBadShapes) {
  EXPECT_NE(message_of(two_port({0.0, 0.0}, {{1.0}, {1.0}, {1.0}, {1.0}})).find("zero polynomial"),
            std::string::npos);
  EXPECT_NE(message_of(two_port({1.0}, {{1.0}, {1.0}, {1.0}, {std::nan("")}}))
                .find("H[1][1] has a coefficient that is not finite"),
            std::string::npos);
  EXPECT_NE(message_of(two_port({1.0}, {{1.0}, {1.0}, {1.0}})).find("3 numerators for 2 ports"),
            std::string::npos);
  PortOperator twice = two_port({1.0}, {{1.0}, {1.0}, {1.0}, {1.0}});
  twice.chambers[1] = Chamber::LeftUpper;
  EXPECT_NE(message_of(twice).find("chamber LeftUpper is ports 0 and 1"), std::string::npos);
  std::vector<double> long_den(kMaxPortOrder + 2, 1.0);
  EXPECT_NE(message_of(two_port(long_den, {{1.0}, {1.0}, {1.0}, {1.0}})).find("deg den = 17"),
            std::string::npos);
}

}  // namespace
}  // namespace hisnet::runtime
