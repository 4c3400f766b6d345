// The MIMO minimal realisation of a port operator's remainder (runtime/vehicle/port_realisation.h).

#include <gtest/gtest.h>

#include <complex>
#include <random>

#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/port_realisation.h"
#include "runtime/vehicle/port_split.h"
#include "tests/runtime/port_model_test_support.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

Eigen::MatrixXcd realised(const PortRealisation& r, std::complex<double> s) {
  const Eigen::Index n = r.states();
  const Eigen::MatrixXcd sI_A =
      s * Eigen::MatrixXcd::Identity(n, n) - r.A.cast<std::complex<double>>();
  return r.C.cast<std::complex<double>>() *
         sI_A.partialPivLu().solve(r.B.cast<std::complex<double>>());
}

void expect_reproduces(const PortSplit& split, const PortRealisation& r, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int point = 0; point < 10; ++point) {
    const std::complex<double> s = testing::random_test_point(rng);
    const Eigen::MatrixXcd R = evaluate_port_remainder(split, s);
    EXPECT_LE((realised(r, s) - R).norm(), 1e-10 * R.norm())
        << "s = " << s << testing::seed_note(seed);
  }
}

// N17 (C | (R + I)) at the accumulator inlet, R 1e8, I 1e6, C 1e-11 (docs/MODEL.md §3.4).
BranchOperator n17(const VehicleParameters& p) {
  const double R = 1e8, I = 1e6, C = 1e-11;
  return branch_from_network_impedance({R, I}, {1.0, R * C, I * C}, p.C_A);
}

TEST(PortRealisation, RankOneBenchmarkFormRemainderGetsDegQStatesNotTwiceThat) {
  const VehicleParameters p = VehicleParameters::defaults();
  for (const char X : {'A', 'B'}) {
    const PortSplit split =
        split_port_operator(port_operator_from_branch(p, n17(p), X), "pipeline");
    ASSERT_EQ(split.order(), 2);
    const PortRealisation r = realise_port_remainder(split);
    EXPECT_EQ(r.states(), 2) << X;  // the k deg den = 4 companion states reduce to 2
    expect_reproduces(split, r, testing::test_seed());
  }
}

TEST(PortRealisation, FullRankRemainderKeepsEveryState) {
  // R = N0/(s^2 + 3 s + 2) + ... with N0, N1 generic symmetric 2 x 2: McMillan degree 4.
  const PortOperator h{{Chamber::LeftUpper, Chamber::RightLower},
                       {2.0, 3.0, 1.0},
                       {{1.0, 0.5}, {0.2, -0.7}, {0.2, -0.7}, {-0.4, 2.0}}};
  const PortSplit split = split_port_operator(h, "pipeline A");
  const PortRealisation r = realise_port_remainder(split);
  EXPECT_EQ(r.states(), 4);
  expect_reproduces(split, r, testing::test_seed());
}

TEST(PortRealisation, CommonFactorOfEveryEntryAndTheDenominatorCancels) {
  // Every entry (s + 5) n_ij / ((s + 5)(s + 1)): McMillan degree 2 (a rank-2 pole at -1).
  const PortOperator h{{Chamber::LeftUpper, Chamber::RightLower},
                       {5.0, 6.0, 1.0},
                       {{10.0, 2.0}, {5.0, 1.0}, {5.0, 1.0}, {15.0, 3.0}}};
  const PortSplit split = split_port_operator(h, "pipeline A");
  const PortRealisation r = realise_port_remainder(split);
  EXPECT_EQ(r.states(), 2);
  expect_reproduces(split, r, testing::test_seed());
}

TEST(PortRealisation, PolynomialOperatorHasNoStates) {
  const VehicleParameters p = VehicleParameters::defaults();
  const PortSplit split =
      split_port_operator(port_operator_from_branch(p, benchmark_branch(p), 'A'), "pipeline A");
  EXPECT_EQ(realise_port_remainder(split).states(), 0);
}

TEST(PortRealisation, BadlyScaledHighOrderRemainderIsReproduced) {
  // Poles spread over 1 .. 1e4 rad/s, numerators of physical size (1e10).
  const std::vector<double> den =
      testing::poly_mul(testing::poly_mul({1.0, 1.0}, {1e2, 1.0}), {1e8, 1e3, 1.0});
  const std::vector<double> a{3e10, 2e8, 1e6, 0.0}, b{1e10, 0.0, 5e5}, c{2e12, 1e9};
  const PortOperator h{{Chamber::LeftUpper, Chamber::RightLower}, den, {a, b, b, c}};
  const PortSplit split = split_port_operator(h, "pipeline A");
  const PortRealisation r = realise_port_remainder(split);
  EXPECT_LE(r.states(), 8);
  EXPECT_GE(r.states(), 4);
  expect_reproduces(split, r, testing::test_seed());
}

}  // namespace
}  // namespace hisnet::runtime
