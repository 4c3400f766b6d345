#include "runtime/numerics/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "runtime/errors.h"
#include "runtime/load_cases/bump.h"
#include "runtime/numerics/metrics.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/runtime/test_networks.h"

namespace hisnet::runtime {
namespace {

using half_car::Input;
using half_car::Output;

StateSpace benchmark_model() {
  const auto p = VehicleParameters::defaults();
  return half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
}

TEST(Simulator, RollMomentStepSettlesAtTheStaticCompliance) {
  const StateSpace ss = benchmark_model();
  InputHistory input = zero_input_history(3, 6001, 1e-3);
  input.u.row(Input::kMx).setConstant(1000.0);  // applied from t = 0
  const SimulationResult r = simulate(ss, input);
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::MatrixXcd H0 = frequency_response(ss, 0.0);
  for (const int out : {Output::kTheta, Output::kFL, Output::kFtR, Output::kDeltaR}) {
    const double expected = 1000.0 * H0(out, Input::kMx).real();
    EXPECT_NEAR(r.outputs(6000, out), expected, 1e-9 * std::abs(expected) + 1e-15)
        << ss.output_names[out];
  }
}

// Steady sinusoidal road input: the last periods' complex gain equals H(j omega) for every output,
// including those with rate feedthrough (tyre forces) and body acceleration.
TEST(Simulator, SinusoidalSteadyStateMatchesFrequencyResponse) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, g, g);
  const double f = 3.0, w = 2.0 * std::numbers::pi * f, h = 1e-3;
  const Eigen::Index N = 20001;
  InputHistory input = zero_input_history(3, N, h);
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = k * h;
    input.u(Input::kZrR, k) = 0.01 * std::sin(w * t);
    input.du(Input::kZrR, k) = 0.01 * w * std::cos(w * t);
  }
  const SimulationResult r = simulate(ss, input);
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::MatrixXcd H = frequency_response(ss, std::complex<double>(0.0, w));
  const Eigen::Index start = N - 1 - 3000;  // last 3 s = 9 periods
  for (int out = 0; out < 9; ++out) {
    std::complex<double> gain = 0.0;  // projection onto e^{j w t}
    for (Eigen::Index k = start; k < N - 1; ++k) {
      gain += r.outputs(k, out) * std::exp(std::complex<double>(0.0, -w * k * h));
    }
    gain *= 2.0 / (0.01 * static_cast<double>(N - 1 - start));
    const std::complex<double> expected = H(out, Input::kZrR) * std::complex<double>(0.0, -1.0);
    EXPECT_LT(std::abs(gain - expected), 1e-6 * std::abs(expected)) << ss.output_names[out];
  }
}

TEST(Simulator, UnstableModelIsReportedWithTheOffendingPole) {
  StateSpace ss = benchmark_model();
  ss.A(5, 1) = 500.0;  // roll: negative stiffness
  InputHistory input = zero_input_history(3, 101, 1e-3);
  input.u.row(Input::kMx).setConstant(1.0);
  const SimulationResult r = simulate(ss, input);
  EXPECT_EQ(r.status, SimulationStatus::kUnstable);
  EXPECT_NE(r.message.find("pole"), std::string::npos) << r.message;
}

TEST(Simulator, OverflowIsReportedAsNonFiniteNotSilentNan) {
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Constant(1, 1, 1e4);
  ss.B = ss.C = Eigen::MatrixXd::Ones(1, 1);
  ss.D = ss.D1 = Eigen::MatrixXd::Zero(1, 1);
  ss.state_names = {"x"};
  ss.input_names = {"u"};
  ss.output_names = {"y"};
  InputHistory input = zero_input_history(1, 1001, 1e-3);
  input.u.setOnes();
  const SimulationResult r = simulate(ss, input);
  EXPECT_EQ(r.status, SimulationStatus::kNonFinite);
  EXPECT_NE(r.message.find("output y is not finite at t = "), std::string::npos) << r.message;
}

TEST(Simulator, MismatchedStepOrShapeIsRejected) {
  const StateSpace ss = benchmark_model();
  EXPECT_THROW(simulate(ss, zero_input_history(3, 10, 2e-3), {1e-3}), ModelError);
  EXPECT_THROW(simulate(ss, zero_input_history(2, 10, 1e-3), {1e-3}), ModelError);
}

TEST(Simulator, RepeatedRunsAreBitwiseIdentical) {
  const StateSpace ss = benchmark_model();
  const InputHistory input = Bump().input_history();
  const SimulationResult a = simulate(ss, input), b = simulate(ss, input);
  EXPECT_TRUE((a.outputs.array() == b.outputs.array()).all());
}

TEST(ResponseChannel, MatchesTheFullSimulation) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n12_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, g, g);
  const InputHistory input = Bump().input_history();
  const SimulationResult full = simulate(ss, input);
  const OutputMetrics m = output_metrics(full);
  const Discretisation disc = discretise(ss, 1e-3, HoldOrder::kCubicHermite, {Input::kZrR});
  const ChannelInput channel = make_channel_input(input, Input::kZrR, HoldOrder::kCubicHermite);
  EXPECT_EQ(channel.first_active, 500);  // the bump starts at 0.5 s
  ChannelWorkspace ws;
  for (const int out : {Output::kFR, Output::kFtR, Output::kZddS, Output::kTheta}) {
    const ChannelOutput row = make_channel_output(ss, out, Input::kZrR);
    const ChannelResult r = run_channel(disc, 0, row, channel, ws);
    EXPECT_TRUE(r.finite);
    EXPECT_NEAR(r.rms, m.rms[out], 1e-12 * m.rms[out]) << ss.output_names[out];
    // The channel's extremes are those of the continuous response: never below the samples'
    // (y = 0 at rest counts), and above them by at most the inter-sample curvature,
    // (omega h)^2 / 8 of the amplitude (< 1e-3 here).
    const double hi = std::max(0.0, full.outputs.col(out).maxCoeff());
    const double lo = std::min(0.0, full.outputs.col(out).minCoeff());
    const double scale = m.peak_abs[out];
    EXPECT_GE(r.max, hi - 1e-12 * scale) << ss.output_names[out];
    EXPECT_LE(r.max, hi + 1e-3 * scale) << ss.output_names[out];
    EXPECT_LE(r.min, lo + 1e-12 * scale) << ss.output_names[out];
    EXPECT_GE(r.min, lo - 1e-3 * scale) << ss.output_names[out];
    EXPECT_EQ(r.peak_abs, std::max(r.max, -r.min)) << ss.output_names[out];
  }
}

}  // namespace
}  // namespace hisnet::runtime
