// Independent second method (brief §6): the exact discretisation with cubic hold against
// SUNDIALS CVODE (Adams, rtol 1e-11) driven by the analytic inputs at the same sample times.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/numerics/metrics.h"
#include "runtime/numerics/simulator.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/runtime/cvode_reference.h"
#include "tests/runtime/test_networks.h"

namespace hisnet::runtime {
namespace {

using testing::cvode_integrate;
using testing::CvodeSettings;
using testing::OdeRhs;

std::vector<double> sample_times(Eigen::Index count, double step) {
  std::vector<double> t(static_cast<std::size_t>(count));
  for (Eigen::Index k = 0; k < count; ++k) t[static_cast<std::size_t>(k)] = k * step;
  return t;
}

// Two passes: a loose one to learn each state's magnitude s_i, then rtol 1e-11 with
// atol_i = 1e-13 max(s_i, 1e-8 max_j s_j): states that are zero by symmetry (heave under a roll
// moment) only carry rounding noise and must not force tiny steps.
Eigen::MatrixXd reference(const OdeRhs& f, Eigen::Index dim, const std::vector<double>& breaks,
                          const std::vector<double>& times) {
  CvodeSettings loose{1e-7, Eigen::VectorXd::Constant(dim, 1e-14)};
  const Eigen::MatrixXd rough =
      cvode_integrate(f, Eigen::VectorXd::Zero(dim), breaks, times, loose);
  CvodeSettings tight;
  const Eigen::VectorXd scale = rough.cwiseAbs().rowwise().maxCoeff();
  tight.atol = 1e-13 * scale.cwiseMax(1e-8 * scale.maxCoeff());
  return cvode_integrate(f, Eigen::VectorXd::Zero(dim), breaks, times, tight);
}

struct BumpComparison {
  double peak_discrete, peak_reference, max_difference;
};

BumpComparison compare_bump(const StateSpace& ss, HoldOrder hold) {
  const Bump bump;
  const InputHistory history = bump.input_history(1e-3);
  const SimulationResult sim = simulate(ss, history, {1e-3, hold});
  EXPECT_TRUE(sim.ok()) << sim.message;
  const Eigen::VectorXd b = ss.B.col(half_car::kZrR);
  const OdeRhs f = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = ss.A * x + b * bump.profile(t);
  };
  const auto times = sample_times(history.num_samples(), 1e-3);
  const Eigen::MatrixXd X =
      reference(f, ss.num_states(), {bump.options().start_time, bump.end_time()}, times);
  Eigen::VectorXd force(X.cols());
  const int r = half_car::kFR, c = half_car::kZrR;
  for (Eigen::Index k = 0; k < X.cols(); ++k) {
    const double t = times[static_cast<std::size_t>(k)];
    force(k) =
        ss.C.row(r).dot(X.col(k)) + ss.D(r, c) * bump.profile(t) + ss.D1(r, c) * bump.rate(t);
  }
  const Eigen::VectorXd discrete = sim.outputs.col(r);
  return {peak_abs(discrete), peak_abs(force), (discrete - force).cwiseAbs().maxCoeff()};
}

struct RollComparison {
  double peak_discrete, peak_reference, max_difference;
};

// The reference integrates the bicycle model inside CVODE (states v_y, r appended), so the
// roll moment is produced independently of Fishhook's exact piecewise integration.
RollComparison compare_fishhook(const StateSpace& ss, const VehicleParameters& p) {
  const Fishhook hook;
  const InputHistory history = hook.input_history(p, 1e-3);
  const SimulationResult sim = simulate(ss, history, {1e-3, HoldOrder::kCubicHermite});
  EXPECT_TRUE(sim.ok()) << sim.message;
  const Eigen::Index n = ss.num_states();
  const Eigen::VectorXd b = ss.B.col(half_car::kMx);
  const BicycleModel& bike = hook.bicycle();
  const double limit = hook.options().acceleration_limit_g * hook.options().gravity;
  const OdeRhs f = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    const Eigen::Vector2d xb = y.tail<2>();
    const double delta = hook.road_wheel_angle(t);
    const Eigen::Vector2d dxb = bike.A() * xb + bike.B() * delta;
    const double a_y = std::clamp(dxb(0) + bike.options().speed * xb(1), -limit, limit);
    dy.resize(n + 2);
    dy.head(n) = ss.A * y.head(n) + b * (p.m_s * p.h_r * a_y);
    dy.tail<2>() = dxb;
  };
  const auto times = sample_times(history.num_samples(), 1e-3);
  const auto& bp = hook.breakpoints();
  const Eigen::MatrixXd Y = reference(f, n + 2, {bp.begin(), bp.end()}, times);
  const Eigen::VectorXd roll = (ss.C.row(half_car::kTheta) * Y.topRows(n)).transpose();
  const Eigen::VectorXd discrete = sim.outputs.col(half_car::kTheta);
  return {peak_abs(discrete), peak_abs(roll), (discrete - roll).cwiseAbs().maxCoeff()};
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(CvodeCrossCheck, BenchmarkBumpPeakForceAgreesTo1e4) {
  const auto p = VehicleParameters::defaults();
  const auto ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  const BumpComparison r = compare_bump(ss, HoldOrder::kCubicHermite);
  EXPECT_LT(relative(r.peak_discrete, r.peak_reference), 1e-4);
  EXPECT_LT(r.max_difference / r.peak_reference, 1e-4);
}

TEST(CvodeCrossCheck, N17BumpPeakForceAgreesTo1e4) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const auto ss = half_car_state_space(p, g, g);
  const BumpComparison r = compare_bump(ss, HoldOrder::kCubicHermite);
  EXPECT_LT(relative(r.peak_discrete, r.peak_reference), 1e-4);
  EXPECT_LT(r.max_difference / r.peak_reference, 1e-4);
}

// Why the default hold is cubic: linear interpolation of a half-sine has mean error
// -h^2/12 z_r'', i.e. the input is scaled by 1 - (omega h)^2/12 with omega = pi v/L_b, which at
// h = 1 ms is 8.2e-5, with no margin to the 1e-4 target (and worse for shorter or faster bumps).
TEST(CvodeCrossCheck, FirstOrderHoldBiasIsOmegaHSquaredOverTwelve) {
  const auto p = VehicleParameters::defaults();
  const auto ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  const BumpComparison foh = compare_bump(ss, HoldOrder::kFirstOrder);
  const BumpComparison cubic = compare_bump(ss, HoldOrder::kCubicHermite);
  const double omega_h = std::numbers::pi * 10.0 / 1.0 * 1e-3;
  const double predicted = omega_h * omega_h / 12.0;
  EXPECT_NEAR(relative(foh.peak_discrete, foh.peak_reference), predicted, 0.05 * predicted);
  EXPECT_LT(foh.peak_discrete, foh.peak_reference);  // the bias shrinks the input
  EXPECT_LT(relative(cubic.peak_discrete, cubic.peak_reference), 1e-3 * predicted);
}

TEST(CvodeCrossCheck, BenchmarkFishhookPeakRollAgreesTo1e4) {
  const auto p = VehicleParameters::defaults();
  const auto ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  const RollComparison r = compare_fishhook(ss, p);
  EXPECT_LT(relative(r.peak_discrete, r.peak_reference), 1e-4);
  EXPECT_LT(r.max_difference / r.peak_reference, 1e-4);
}

TEST(CvodeCrossCheck, N17FishhookPeakRollAgreesTo1e4) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const auto ss = half_car_state_space(p, g, g);
  const RollComparison r = compare_fishhook(ss, p);
  EXPECT_LT(relative(r.peak_discrete, r.peak_reference), 1e-4);
  EXPECT_LT(r.max_difference / r.peak_reference, 1e-4);
}

}  // namespace
}  // namespace hisnet::runtime
