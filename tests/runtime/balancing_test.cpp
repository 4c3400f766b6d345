// Balancing (runtime/numerics/balancing.h) and the poles it makes trustworthy: a stiff passive
// model must come out stable, and a badly scaled similarity transform of a known matrix must give
// back its known eigenvalues.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/numerics/balancing.h"
#include "runtime/numerics/state_space.h"

namespace {

using hisnet::runtime::balanced;

TEST(Balancing, IsASimilarityByPowersOfTwo) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(5, 5);
  for (Eigen::Index i = 0; i < 5; ++i)
    for (Eigen::Index j = 0; j < 5; ++j) A(i, j) = u(rng) * std::pow(10.0, 3.0 * (i - j));
  const Eigen::MatrixXd B = balanced(A);
  // Diagonal unchanged, and each entry is A(i,j) d_j / d_i with d a power of two: the ratio
  // B(i,j) / A(i,j) is a power of two, and consistent (r_ij r_ji = 1).
  for (Eigen::Index i = 0; i < 5; ++i) {
    EXPECT_EQ(B(i, i), A(i, i)) << "seed 7, i " << i;
    for (Eigen::Index j = 0; j < 5; ++j) {
      if (i == j) continue;
      const double r = B(i, j) / A(i, j);
      int e = 0;
      EXPECT_EQ(std::frexp(r, &e), 0.5) << "seed 7, entry " << i << "," << j;
      EXPECT_DOUBLE_EQ(r * (B(j, i) / A(j, i)), 1.0) << "seed 7, entry " << i << "," << j;
    }
  }
  // Balanced: row and column off-diagonal norms within a factor 4 of each other.
  for (Eigen::Index i = 0; i < 5; ++i) {
    const double c = B.col(i).cwiseAbs().sum() - std::abs(B(i, i));
    const double r = B.row(i).cwiseAbs().sum() - std::abs(B(i, i));
    EXPECT_LT(std::max(c / r, r / c), 4.0 + 1e-12) << "seed 7, row " << i;
  }
}

TEST(Balancing, LeavesAMatrixWithAZeroRowAlone) {
  Eigen::MatrixXd A(2, 2);
  A << 1.0, 0.0, 1e9, 2.0;
  EXPECT_EQ(balanced(A), A);
}

TEST(Poles, BadlyScaledSimilarityOfAKnownMatrixGivesItsEigenvalues) {
  // Block diagonal with eigenvalues -1 +/- 8i, -2 +/- 15i, -40, -1e11 (a stiff, passive-like
  // spectrum), hidden by a random orthogonal mix and a diagonal scaling spanning 1e-6..1e6.
  for (const unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 6);
    J.block<2, 2>(0, 0) << -1.0, 8.0, -8.0, -1.0;
    J.block<2, 2>(2, 2) << -2.0, 15.0, -15.0, -2.0;
    J(4, 4) = -40.0;
    J(5, 5) = -1e11;
    J(4, 5) = 1e11;  // far from normal, like the stiff pipeline rows of the half-car
    Eigen::MatrixXd M(6, 6);
    for (Eigen::Index i = 0; i < 6; ++i)
      for (Eigen::Index j = 0; j < 6; ++j) M(i, j) = u(rng);
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(M).householderQ();
    Eigen::VectorXd d(6);
    for (Eigen::Index i = 0; i < 6; ++i) d(i) = std::pow(10.0, 6.0 * u(rng));
    hisnet::runtime::StateSpace ss;
    ss.A = d.asDiagonal() * Q * J * Q.transpose() * d.cwiseInverse().asDiagonal();
    const Eigen::VectorXcd p = hisnet::runtime::poles(ss);
    ASSERT_EQ(p.size(), 6);
    EXPECT_NEAR(p(0).real(), -1e11, 1e11 * 1e-9) << "seed " << seed;
    EXPECT_NEAR(p(1).real(), -40.0, 40.0 * 1e-3) << "seed " << seed;
    EXPECT_NEAR(p(2).real(), -2.0, 1e-3) << "seed " << seed;
    EXPECT_NEAR(std::abs(p(2).imag()), 15.0, 1e-3) << "seed " << seed;
    EXPECT_NEAR(p(4).real(), -1.0, 1e-3) << "seed " << seed;
    EXPECT_NEAR(std::abs(p(4).imag()), 8.0, 1e-3) << "seed " << seed;
    EXPECT_TRUE(hisnet::runtime::is_stable(p)) << "seed " << seed;
  }
}

TEST(Poles, ALeftPoleWithinRoundoffOfTheAxisIsCalledMarginalNotRightHalfPlane) {
  Eigen::VectorXcd p(2);
  p << std::complex<double>(-1.0, 0.0), std::complex<double>(-1e-9, 1e9);
  std::string why;
  EXPECT_FALSE(hisnet::runtime::is_stable(p, &why));
  EXPECT_NE(why.find("damping ratio 1e-18"), std::string::npos) << why;
  EXPECT_NE(why.find("marginally stable"), std::string::npos) << why;
  EXPECT_EQ(why.find("Re >= 0"), std::string::npos) << why;
  EXPECT_EQ(hisnet::runtime::stability(p), hisnet::runtime::Stability::kMarginal);
}

TEST(Poles, StabilityTellsStableMarginalAndUnstableApart) {
  using hisnet::runtime::Stability;
  using hisnet::runtime::stability;
  Eigen::VectorXcd p(2);
  p << std::complex<double>(-2.0, 0.0), std::complex<double>(-0.5, 3.0);
  EXPECT_EQ(stability(p), Stability::kStable);
  p(1) = std::complex<double>(-1e-15, 3.0);  // damping ratio 3e-16: not resolved
  EXPECT_EQ(stability(p), Stability::kMarginal);
  p(1) = std::complex<double>(0.0, 3.0);
  std::string why;
  EXPECT_EQ(stability(p, &why), Stability::kUnstable);
  EXPECT_NE(why.find("Re >= 0"), std::string::npos) << why;
  EXPECT_EQ(stability(Eigen::VectorXcd()), Stability::kStable);  // no states
}

}  // namespace
