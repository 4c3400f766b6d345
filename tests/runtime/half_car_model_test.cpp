#include "runtime/vehicle/half_car_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/vehicle/half_car_frequency_response.h"
#include "runtime/vehicle/his_admittance.h"
#include "tests/runtime/test_networks.h"

namespace hisnet::runtime {
namespace {

using cd = std::complex<double>;
using half_car::Input;
using half_car::Output;

std::vector<double> log_frequencies(double lo, double hi, int count) {
  std::vector<double> f;
  for (int i = 0; i < count; ++i) f.push_back(lo * std::pow(hi / lo, i / (count - 1.0)));
  return f;
}

// Elementwise relative agreement; elements that vanish by symmetry (e.g. heave from a roll
// moment) are compared against 1e-6 of their output row's largest entry: 1e-9 of that is
// 1e-15 of the row, a few ulps, which is all the precision a cancelled entry has.
void expect_responses_agree(const VehicleParameters& p, const BranchOperator& A,
                            const BranchOperator& B, const std::string& label) {
  const StateSpace ss = half_car_state_space(p, A, B);
  double worst = 0.0;
  for (const double f : log_frequencies(0.1, 100.0, 61)) {
    const cd s(0.0, 2.0 * std::numbers::pi * f);
    const Eigen::MatrixXcd direct = half_car_frequency_response(p, A, B, s);
    const Eigen::MatrixXcd realised = frequency_response(ss, s);
    ASSERT_EQ(realised.rows(), 9);
    ASSERT_EQ(realised.cols(), 3);
    for (int i = 0; i < 9; ++i) {
      const double row_scale = direct.row(i).cwiseAbs().maxCoeff();
      for (int j = 0; j < 3; ++j) {
        const double scale = std::max(std::abs(direct(i, j)), 1e-6 * row_scale);
        const double err = std::abs(realised(i, j) - direct(i, j)) / scale;
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-9) << label << ": output " << ss.output_names[i] << " / input "
                             << ss.input_names[j] << " at " << f << " Hz";
      }
    }
  }
  ::testing::Test::RecordProperty("worst_relative_error_" + label, std::to_string(worst));
}

TEST(HalfCarModel, StateSpaceMatchesDirectLaplaceSolveForBenchmark) {
  const auto p = VehicleParameters::defaults();
  expect_responses_agree(p, benchmark_branch(p), benchmark_branch(p), "benchmark");
}

TEST(HalfCarModel, StateSpaceMatchesDirectLaplaceSolveForRationalBranches) {
  const auto p = VehicleParameters::defaults();
  expect_responses_agree(p, testing::n17_branch(p.C_A), testing::n17_branch(p.C_A), "N17");
  expect_responses_agree(p, testing::n12_branch(p.C_A), testing::n12_branch(p.C_A), "N12");
  expect_responses_agree(p, testing::n9_branch(p.C_A), testing::n9_branch(p.C_A), "N9");
  expect_responses_agree(p, testing::n2_branch(p.C_A), testing::n2_branch(p.C_A), "N2");
}

TEST(HalfCarModel, StateSpaceMatchesDirectSolveForAsymmetricVehicleAndUnequalPipelines) {
  auto p = VehicleParameters::defaults();
  p.set("l_L", 0.7);
  p.set("m_uR", 45.0);
  p.set("k_R", 27000.0);
  p.set("c_tL", 300.0);
  p.set("R_u", 1.5e8);
  expect_responses_agree(p, testing::n17_branch(p.C_A), testing::n2_branch(4e-10), "mixed");
}

TEST(HalfCarModel, BranchStatesAreDegQPerPipelineWithoutIntegrators) {
  const auto p = VehicleParameters::defaults();
  EXPECT_EQ(half_car_state_space(p, benchmark_branch(p), benchmark_branch(p)).num_states(), 8);
  EXPECT_EQ(
      half_car_state_space(p, testing::n2_branch(p.C_A), testing::n2_branch(p.C_A)).num_states(),
      8);
  const auto n17 = testing::n17_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, n17, n17);
  EXPECT_EQ(ss.num_states(), 12);
  EXPECT_EQ(ss.state_names[8], "eta_A1");
  EXPECT_EQ(ss.state_names[11], "eta_B2");
  // docs/MODEL.md §3.4 numerical trap: no spurious poles at the origin.
  const Eigen::VectorXcd pl = poles(ss);
  for (Eigen::Index i = 0; i < pl.size(); ++i) EXPECT_GT(std::abs(pl(i)), 1.0) << pl(i);
  EXPECT_TRUE(is_stable(ss));
}

TEST(HalfCarModel, NamesFollowTheDocumentedLayout) {
  const auto p = VehicleParameters::defaults();
  const StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  EXPECT_EQ(ss.input_names, (std::vector<std::string>{"z_rL", "z_rR", "M_x"}));
  EXPECT_EQ(ss.output_names[Output::kFR], "F_R");
  EXPECT_EQ(ss.output_names[Output::kZddS], "zdd_s");
  EXPECT_EQ(ss.state_names[1], "theta");
  EXPECT_EQ(output_index(ss, "F_tR"), Output::kFtR);
  EXPECT_THROW(output_index(ss, "F_X"), ModelError);
}

// Roll of the body relative to the axle, phi = (Delta_R - Delta_L)/(l_L + l_R), under a static
// M_x: the struts resist with K_roll = k_L l_L^2 + k_R l_R^2 + 2 l^2 (A_u + A_l)^2 / C_A
// (docs/MODEL.md §3.3 roll mode: xi_A = -xi_B = (A_u + A_l) l theta, energy sum xi^2 / (2 C_A)).
TEST(HalfCarModel, StaticSuspensionRollStiffnessIsSpringsPlusAccumulators) {
  const auto p = VehicleParameters::defaults();
  const double l = p.l_L, Au = p.upper_area(), Al = p.lower_area();
  const double k_roll =
      p.k_L * p.l_L * p.l_L + p.k_R * p.l_R * p.l_R + 2.0 * l * l * (Au + Al) * (Au + Al) / p.C_A;
  EXPECT_NEAR(k_roll, 28125.0 + 39.7e3, 50.0);  // docs/MODEL.md §6.2 derived numbers
  const StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  for (const auto& H :
       {frequency_response(ss, 0.0),
        half_car_frequency_response(p, benchmark_branch(p), benchmark_branch(p), 0.0)}) {
    const cd phi =
        (H(Output::kDeltaR, Input::kMx) - H(Output::kDeltaL, Input::kMx)) / (p.l_L + p.l_R);
    EXPECT_NEAR(phi.real(), 1.0 / k_roll, 1e-12 / k_roll);
    EXPECT_NEAR(phi.imag(), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(H(Output::kZs, Input::kMx)), 0.0, 1e-15);  // symmetric: no heave
  }
}

// The body roll angle theta also includes the tyres, in series: 2 l^2 k_t per axle.
TEST(HalfCarModel, StaticBodyRollAddsTyreComplianceInSeries) {
  const auto p = VehicleParameters::defaults();
  const double l = p.l_L, Au = p.upper_area(), Al = p.lower_area();
  const double k_susp = 2.0 * p.k_L * l * l + 2.0 * l * l * (Au + Al) * (Au + Al) / p.C_A;
  const double k_tyre = p.k_tL * p.l_L * p.l_L + p.k_tR * p.l_R * p.l_R;
  const StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  const cd theta = frequency_response(ss, 0.0)(Output::kTheta, Input::kMx);
  EXPECT_NEAR(theta.real(), 1.0 / k_susp + 1.0 / k_tyre, 1e-12 * theta.real());
}

TEST(HalfCarModel, SymmetricVehicleGivesMirrorSymmetricResponses) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, g, g);
  for (const double f : log_frequencies(0.1, 100.0, 13)) {
    const Eigen::MatrixXcd H = frequency_response(ss, cd(0.0, 2.0 * std::numbers::pi * f));
    const auto close = [&](cd a, cd b) {
      return std::abs(a - b) <= 1e-10 * std::max(std::abs(a), std::abs(b));
    };
    EXPECT_TRUE(close(H(Output::kFL, Input::kZrL), H(Output::kFR, Input::kZrR))) << f;
    EXPECT_TRUE(close(H(Output::kFL, Input::kZrR), H(Output::kFR, Input::kZrL))) << f;
    EXPECT_TRUE(close(H(Output::kFtL, Input::kZrL), H(Output::kFtR, Input::kZrR))) << f;
    EXPECT_TRUE(close(H(Output::kDeltaL, Input::kZrL), H(Output::kDeltaR, Input::kZrR))) << f;
    EXPECT_TRUE(close(H(Output::kZs, Input::kZrL), H(Output::kZs, Input::kZrR))) << f;
    EXPECT_TRUE(close(H(Output::kTheta, Input::kZrL), -H(Output::kTheta, Input::kZrR))) << f;
  }
}

// Reciprocity: the dynamic stiffness is symmetric (Y_LR = Y_RL), so the road at one wheel
// excites the other tyre exactly as the other way round, even for an asymmetric vehicle.
TEST(HalfCarModel, CrossTyreForceTransfersAreReciprocal) {
  auto p = VehicleParameters::defaults();
  p.set("l_R", 0.8);
  p.set("m_uL", 35.0);
  p.set("k_tR", 180000.0);
  p.set("c_tR", 250.0);
  const StateSpace ss =
      half_car_state_space(p, testing::n17_branch(p.C_A), testing::n12_branch(3e-10));
  for (const double f : log_frequencies(0.1, 100.0, 13)) {
    const Eigen::MatrixXcd H = frequency_response(ss, cd(0.0, 2.0 * std::numbers::pi * f));
    const cd a = H(Output::kFtR, Input::kZrL), b = H(Output::kFtL, Input::kZrR);
    EXPECT_LT(std::abs(a - b), 1e-9 * std::abs(a)) << f;
  }
}

TEST(HisAdmittance, IsSymmetricAndPassiveOnTheImaginaryAxis) {
  const auto p = VehicleParameters::defaults();
  for (const auto& g :
       {benchmark_branch(p), testing::n17_branch(p.C_A), testing::n12_branch(p.C_A)}) {
    for (const double f : log_frequencies(0.1, 100.0, 13)) {
      const Eigen::Matrix2cd Y =
          his_mechanical_admittance(p, g, g, cd(0.0, 2.0 * std::numbers::pi * f));
      EXPECT_EQ(Y(0, 1), Y(1, 0));
      const Eigen::Matrix2d herm = (0.5 * (Y + Y.adjoint())).real();
      EXPECT_GT(herm.eigenvalues().real().minCoeff(), 0.0) << f;  // Re Y > 0: dissipative
    }
  }
}

TEST(HisAdmittance, ModalValuesMatchModelMdDerivedNumbers) {
  const auto p = VehicleParameters::defaults();
  const auto g = benchmark_branch(p);
  // At any s the benchmark's Re Y is frequency independent: R_a adds to the valve damping.
  const Eigen::Matrix2cd Y = his_mechanical_admittance(p, g, g, cd(0.0, 10.0));
  EXPECT_NEAR((Y(0, 0) + Y(0, 1)).real(), 1654.0, 1.0);  // bounce damping per station
  EXPECT_NEAR((Y(0, 0) - Y(0, 1)).real(), 2949.0, 1.0);  // roll damping per station
  EXPECT_LT(Y(0, 1).real(), 0.0);                        // interconnection (docs/MODEL.md §3.3)
  const Eigen::Matrix2cd K = his_strut_stiffness(p, g, g, 0.0);
  EXPECT_NEAR((K(0, 0) - K(0, 1)).real(), 35.3e3, 0.1e3);  // roll spring per station
  EXPECT_NEAR((K(0, 0) + K(0, 1)).real(), 267.0, 5.0);     // bounce: (A_l - A_u)^2 / C_A
  EXPECT_THROW(his_mechanical_admittance(p, g, g, 0.0), ModelError);
}

TEST(HalfCarModel, InvalidBranchIsRejectedWithItsLabel) {
  const auto p = VehicleParameters::defaults();
  try {
    half_car_state_space(p, benchmark_branch(p), {{1.0}, {0.0}});
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("branch B: leading coefficient"), std::string::npos)
        << e.what();
  }
}

TEST(HalfCarModel, NegativeInertanceThatBreaksTheMassMatrixIsRejected) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n2_branch(p.C_A, -1e9);
  try {
    half_car_state_space(p, g, g);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
}

TEST(HalfCarModel, InvalidParametersAreRejected) {
  auto p = VehicleParameters::defaults();
  p.D_r = 0.06;  // bypass set(): validate() must still catch it
  EXPECT_THROW(half_car_state_space(p, benchmark_branch(p), benchmark_branch(p)), ParameterError);
}

TEST(HalfCarModel, TyreDampingIsTheOnlyRateFeedthroughOfTheBenchmark) {
  const auto p = VehicleParameters::defaults();
  const StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(9, 3);
  expected(Output::kFtL, Input::kZrL) = p.c_tL;
  expected(Output::kFtR, Input::kZrR) = p.c_tR;
  EXPECT_TRUE(ss.D1.isApprox(expected, 0.0)) << ss.D1;
  auto q = p;
  q.set("c_tL", 0.0);
  q.set("c_tR", 0.0);
  EXPECT_TRUE(half_car_state_space(q, benchmark_branch(q), benchmark_branch(q)).D1.isZero(0.0));
}

TEST(StateSpace, IsStableNamesTheOffendingPole) {
  StateSpace ss;
  ss.A = Eigen::Vector2d(-1.0, 0.5).asDiagonal();
  ss.B = Eigen::MatrixXd::Ones(2, 1);
  ss.C = Eigen::MatrixXd::Ones(1, 2);
  ss.D = ss.D1 = Eigen::MatrixXd::Zero(1, 1);
  std::string why;
  EXPECT_FALSE(is_stable(ss, &why));
  EXPECT_NE(why.find("pole 0.5+0i"), std::string::npos) << why;
  ss.A(1, 1) = 0.0;
  EXPECT_FALSE(is_stable(ss, &why));  // marginal is not asymptotically stable
  ss.A(1, 1) = -2.0;
  EXPECT_TRUE(is_stable(ss));
}

TEST(StateSpace, ShapeMismatchIsRejected) {
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(2, 2);
  ss.B = Eigen::MatrixXd::Zero(3, 1);
  ss.C = Eigen::MatrixXd::Zero(1, 2);
  ss.D = ss.D1 = Eigen::MatrixXd::Zero(1, 1);
  EXPECT_THROW(validate_state_space(ss), ModelError);
}

}  // namespace
}  // namespace hisnet::runtime
