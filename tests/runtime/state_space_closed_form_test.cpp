// The half-car state space built from the generated closed form
// (runtime/vehicle/half_car_model.cpp) against the independent numeric Eigen assembly
// (numeric_state_space_reference.cpp): same state order and the same branch realisation, so every
// matrix agrees entry by entry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "runtime/errors.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/runtime/numeric_state_space_reference.h"
#include "tests/runtime/test_networks.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

// |a - b| <= tol * (|b| + scale of b's block), so entries that are zero in one path and rounding
// noise in the other are judged against the block, not against zero.
void expect_matrix_near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::string& what,
                        const std::string& note) {
  ASSERT_EQ(a.rows(), b.rows()) << what << note;
  ASSERT_EQ(a.cols(), b.cols()) << what << note;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const double row_scale = b.row(i).cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      const double tol = 1e-12 * std::abs(b(i, j)) + 1e-13 * row_scale;
      EXPECT_LE(std::abs(a(i, j) - b(i, j)), tol)
          << what << "(" << i << "," << j << ") = " << a(i, j) << " vs " << b(i, j) << note;
    }
  }
}

void expect_same_state_space(const StateSpace& a, const StateSpace& b, const std::string& note) {
  expect_matrix_near(a.A, b.A, "A", note);
  expect_matrix_near(a.B, b.B, "B", note);
  expect_matrix_near(a.C, b.C, "C", note);
  expect_matrix_near(a.D, b.D, "D", note);
  expect_matrix_near(a.D1, b.D1, "D1", note);
  EXPECT_EQ(a.state_names, b.state_names) << note;
  EXPECT_EQ(a.input_names, b.input_names) << note;
  EXPECT_EQ(a.output_names, b.output_names) << note;
}

VehicleParameters random_vehicle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> factor(0.6, 1.6);
  auto p = VehicleParameters::defaults();
  for (const char* name : {"m_s", "I_r", "m_uL", "m_uR", "l_L", "l_R", "k_L", "k_R", "k_tL", "k_tR",
                           "c_tL", "c_tR", "R_u", "R_l", "R_a", "C_A"}) {
    p.set(name, p.get(name) * factor(rng));
  }
  return p;
}

TEST(StateSpaceClosedForm, EqualsNumericAssemblyForEveryBranchShapeAtRandomVehicles) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> decade(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const VehicleParameters p = random_vehicle(rng);
    const double R = testing::kR * std::pow(10.0, decade(rng));
    const double I = testing::kI * std::pow(10.0, decade(rng));
    const double C = testing::kC * std::pow(10.0, decade(rng));
    const BranchOperator shapes[] = {
        benchmark_branch(p), testing::n2_branch(p.C_A, I), testing::n9_branch(p.C_A, I, C),
        testing::n12_branch(p.C_A, R, I, C), testing::n17_branch(p.C_A, R, I, C)};
    const auto& a = shapes[trial % 5];
    const auto& b = shapes[(trial / 5) % 5];  // unequal pipelines too
    const std::string note =
        " (trial " + std::to_string(trial) + ", " + hisnet::testing::seed_note(seed) + ")";
    expect_same_state_space(half_car_state_space(p, a, b),
                            hisnet::testing::numeric_half_car_state_space(p, a, b), note);
  }
}

TEST(StateSpaceClosedForm, ReusedOutputGivesTheSameMatricesAsAFreshOne) {
  const auto p = VehicleParameters::defaults();
  StateSpace reused;
  const BranchOperator n17 = testing::n17_branch(p.C_A), bench = benchmark_branch(p);
  // Layout changes in both directions (12 -> 8 -> 10 -> 12 states) keep names and sizes right.
  for (const auto* pair : {&n17, &bench, &n17}) {
    half_car_state_space(p, *pair, *pair, reused);
    expect_same_state_space(reused, half_car_state_space(p, *pair, *pair), "");
  }
  half_car_state_space(p, n17, bench, reused);
  expect_same_state_space(reused, half_car_state_space(p, n17, bench), " (n17, benchmark)");
  EXPECT_EQ(reused.state_names.back(), "eta_A2");
  half_car_state_space(p, bench, n17, reused);
  EXPECT_EQ(reused.state_names.back(), "eta_B2");
  EXPECT_EQ(reused.state_names[8], "eta_B1");
}

TEST(StateSpaceClosedForm, NegativeInertanceTermIsReportedAsNonPositiveMass) {
  const auto p = VehicleParameters::defaults();
  // G = -1e9 s^2 + 1/C_A: a negative inerter larger than the body masses (not passive).
  const BranchOperator bad{{1.0 / p.C_A, 0.0, -1e9}, {1.0}};
  try {
    half_car_state_space(p, bad, bad);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("mass matrix not positive definite"), std::string::npos)
        << e.what();
  }
  // A small negative term keeps the mass matrix positive definite and is accepted.
  const BranchOperator small{{1.0 / p.C_A, 0.0, -1.0}, {1.0}};
  EXPECT_NO_THROW(half_car_state_space(p, small, small));
}

TEST(StateSpaceClosedForm, BranchOfTooHighOrderIsAClearError) {
  const auto p = VehicleParameters::defaults();
  BranchOperator g{{1.0}, Polynomial(kMaxBranchOrder + 2, 1.0)};
  try {
    half_car_state_space(p, g, g);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the largest branch order"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hisnet::runtime
