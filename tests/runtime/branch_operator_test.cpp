#include "runtime/vehicle/branch_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/polynomial.h"
#include "runtime/vehicle/branch_realisation.h"
#include "tests/runtime/test_networks.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

using cd = std::complex<double>;

std::string model_error(const BranchOperator& g) {
  try {
    split_branch(g, "branch A");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no ModelError)";
}

cd realisation_response(const BranchRealisation& r, cd s) {
  if (r.A.rows() == 0) return 0.0;
  const Eigen::MatrixXcd M =
      s * Eigen::MatrixXcd::Identity(r.A.rows(), r.A.rows()) - r.A.cast<cd>();
  return (r.C.cast<cd>() * M.partialPivLu().solve(r.B.cast<cd>()))(0);
}

TEST(Polynomial, DegreeIgnoresTrailingZeros) {
  EXPECT_EQ(degree({1.0, 2.0, 0.0, 0.0}), 1);
  EXPECT_EQ(degree({0.0, 0.0}), -1);
  EXPECT_EQ(trimmed({3.0, 0.0}).size(), 1u);
}

TEST(Polynomial, DivisionReconstructsNumeratorAtRandomPoints) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coeff(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    Polynomial num(1 + trial % 6), den(1 + trial % 4);
    for (double& c : num) c = coeff(rng);
    for (double& c : den) c = coeff(rng);
    den.back() = 1.0 + std::abs(den.back());
    const auto division = divide(num, den);
    EXPECT_LT(degree(division.remainder), degree(den));
    for (const cd s : {cd(0.3, 0.7), cd(-1.1, 0.2), cd(2.0, -3.0)}) {
      const cd lhs = evaluate(num, s);
      const cd rhs =
          evaluate(division.quotient, s) * evaluate(den, s) + evaluate(division.remainder, s);
      EXPECT_LT(std::abs(lhs - rhs), 1e-12 * (1.0 + std::abs(lhs)))
          << hisnet::testing::seed_note(seed);
    }
  }
}

TEST(BranchOperator, BenchmarkSplitsIntoDampingAndStiffnessOnly) {
  const auto p = VehicleParameters::defaults();
  const BranchSplit split = split_branch(benchmark_branch(p), "benchmark");
  EXPECT_DOUBLE_EQ(split.g0, 1.0 / p.C_A);
  EXPECT_DOUBLE_EQ(split.g1, p.R_a);
  EXPECT_EQ(split.g2, 0.0);
  EXPECT_EQ(realise_branch_remainder(split).A.rows(), 0);
}

TEST(BranchOperator, N17SplitMatchesModelMdWorkedExample) {
  // G = (1/C + 1/C_A) - (1/C)/(I C s^2 + R C s + 1)  (docs/MODEL.md §3.4).
  const double C_A = 3.7e-10, R = testing::kR, I = testing::kI, C = testing::kC;
  const BranchSplit split = split_branch(testing::n17_branch(C_A), "N17");
  EXPECT_NEAR(split.g0, 1.0 / C + 1.0 / C_A, 1e-12 * (1.0 / C));
  EXPECT_EQ(split.g1, 0.0);
  EXPECT_EQ(split.g2, 0.0);
  const BranchRealisation r = realise_branch_remainder(split);
  EXPECT_EQ(r.A.rows(), 2);
  for (const double f : {0.1, 3.0, 50.0, 1000.0}) {
    const cd s(0.0, 2.0 * std::numbers::pi * f);
    const cd expected = -(1.0 / C) / (I * C * s * s + R * C * s + 1.0);
    EXPECT_LT(std::abs(realisation_response(r, s) - expected), 1e-11 * std::abs(expected)) << f;
  }
}

TEST(BranchOperator, InertanceInSeriesBecomesAMassTerm) {
  const BranchSplit split = split_branch(testing::n2_branch(3.7e-10), "N2");
  EXPECT_NEAR(split.g2, testing::kI, 1e-6);
  EXPECT_NEAR(split.g0, 1.0 / 3.7e-10, 1e-3);
  EXPECT_EQ(realise_branch_remainder(split).A.rows(), 0);
}

TEST(BranchOperator, NetworkImpedanceConstructionEvaluatesToSZnPlusAccumulator) {
  const double C_A = 3.7e-10;
  const BranchOperator g = testing::n12_branch(C_A);
  for (const double f : {0.5, 5.0, 80.0}) {
    const cd s(0.0, 2.0 * std::numbers::pi * f);
    const double R = testing::kR, I = testing::kI, C = testing::kC;
    const cd zn = (R * I * C * s * s + I * s + R) / (I * C * s * s + 1.0);
    const cd expected = s * zn + 1.0 / C_A;
    EXPECT_LT(std::abs(evaluate_branch(g, s) - expected), 1e-12 * std::abs(expected));
  }
}

TEST(BranchOperator, ZeroLeadingDenominatorCoefficientIsRejected) {
  const std::string msg = model_error({{1.0, 2.0}, {1.0, 0.0}});
  EXPECT_NE(msg.find("branch A: leading coefficient Q[1] of the denominator is 0"),
            std::string::npos)
      << msg;
}

TEST(BranchOperator, NonFiniteCoefficientIsRejected) {
  const std::string msg = model_error({{1.0, std::numeric_limits<double>::quiet_NaN()}, {1.0}});
  EXPECT_NE(msg.find("branch A: coefficient P[1] = nan is not finite"), std::string::npos) << msg;
}

TEST(BranchOperator, ExcessBeyondSecondOrderIsRejected) {
  const std::string msg = model_error({{0.0, 0.0, 0.0, 1.0}, {1.0}});
  EXPECT_NE(msg.find("deg P = 3 exceeds deg Q + 2 = 2"), std::string::npos) << msg;
  EXPECT_NE(model_error({{}, {1.0}}).find("no coefficients"), std::string::npos);
}

TEST(BranchRealisation, CommonFactorIsCancelled) {
  // G = (s + 3)(2 s + 5)/((s + 3)(s^2 + s + 7)) has a minimal realisation of order 2, not 3.
  const Polynomial num = multiply({3.0, 1.0}, {5.0, 2.0});
  const Polynomial den = multiply({3.0, 1.0}, {7.0, 1.0, 1.0});
  const BranchSplit split = split_branch({num, den}, "common factor");
  const BranchRealisation r = realise_branch_remainder(split);
  EXPECT_EQ(r.A.rows(), 2);
  for (const cd s : {cd(0.0, 1.0), cd(0.5, 4.0), cd(0.0, 30.0)}) {
    const cd expected = cd(5.0, 0.0) + s * 2.0;
    const cd G = split.g0 + split.g1 * s + realisation_response(r, s);
    EXPECT_LT(std::abs(G * (s * s + s + 7.0) - expected), 1e-10 * std::abs(expected));
  }
}

TEST(BranchRealisation, CommonFactorOfASecondOrderBranchLeavesOneState) {
  // G = 4 (s + 3)/((s + 3)(s + 10)): the unrolled n = 2 path must drop the cancelled mode.
  const Polynomial den = multiply({3.0, 1.0}, {10.0, 1.0});
  const BranchSplit split = split_branch({{12.0, 4.0}, den}, "cancelled");
  const BranchRealisation r = realise_branch_remainder(split);
  ASSERT_EQ(r.A.rows(), 1);
  EXPECT_NEAR(r.A(0, 0), -10.0, 1e-9);
  for (const cd s : {cd(0.0, 1.0), cd(0.5, 4.0), cd(0.0, 30.0)}) {
    const cd expected = 4.0 / (s + 10.0);
    EXPECT_LT(std::abs(realisation_response(r, s) - expected), 1e-10 * std::abs(expected));
  }
}

TEST(BranchRealisation, RandomRemaindersOfOrderOneToSixAreRealisedExactly) {
  // Orders 1 and 2 take the unrolled path, 3..6 the general Arnoldi loop.
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> root(0.2, 5.0), coeff(-2.0, 2.0), scale(-3.0, 3.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 6;
    const double w = std::pow(10.0, scale(rng));  // frequency scale of the roots
    Polynomial den{1.0};
    for (int k = 0; k < n; ++k) den = multiply(den, {w * root(rng), 1.0});  // stable roots
    den = scaled(den, std::pow(10.0, scale(rng)));
    Polynomial num(static_cast<size_t>(n) + 2);
    for (double& c : num) c = coeff(rng) * std::pow(w, -static_cast<double>(&c - num.data()));
    const BranchSplit split = split_branch({num, den}, "random");
    const BranchRealisation r = realise_branch_remainder(split);
    EXPECT_EQ(r.A.rows(), n) << "trial " << trial << ", " << hisnet::testing::seed_note(seed);
    Polynomial remainder(split.remainder.data(), split.remainder.data() + split.remainder.size());
    for (const double f : {0.1, 1.0, 10.0}) {
      const cd s(0.0, f * w);
      const cd expected = evaluate(remainder, s) / evaluate(den, s);
      EXPECT_LT(std::abs(realisation_response(r, s) - expected), 1e-9 * std::abs(expected) + 1e-14)
          << "n = " << n << ", trial " << trial << ", " << hisnet::testing::seed_note(seed);
    }
  }
}

TEST(BranchRealisation, PolynomialBranchWrittenAsRatioHasNoStates) {
  // (1/C_A) (s + 2)/(s + 2): a pure stiffness written with a common factor.
  const double k = 1.0 / 3.7e-10;
  const BranchSplit split = split_branch({{2.0 * k, k}, {2.0, 1.0}}, "ratio");
  EXPECT_NEAR(split.g0, k, 1e-6 * k);
  EXPECT_EQ(realise_branch_remainder(split).A.rows(), 0);
}

TEST(BranchRealisation, RealisedPolesAreTheDenominatorRoots) {
  const BranchSplit split = split_branch(testing::n17_branch(3.7e-10), "N17");
  const BranchRealisation r = realise_branch_remainder(split);
  const Eigen::VectorXcd ev = r.A.eigenvalues();
  // I C s^2 + R C s + 1 = 0 -> s = (-R C +- sqrt(R^2 C^2 - 4 I C)) / (2 I C).
  const double IC = testing::kI * testing::kC, RC = testing::kR * testing::kC;
  const cd root = (-RC + std::sqrt(cd(RC * RC - 4.0 * IC))) / (2.0 * IC);
  const double d = std::min(std::abs(ev(0) - root), std::abs(ev(1) - root));
  EXPECT_LT(d, 1e-10 * std::abs(root));
}

}  // namespace
}  // namespace hisnet::runtime
