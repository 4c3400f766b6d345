// The channel kernel reports the extremes of the continuous-time response (docs/MODEL.md §5.4):
// one-sided limits at input kinks and the inter-sample extremum, so J and the peak roll do not
// depend on the step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/input_history.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/runtime/test_networks.h"

namespace hisnet::runtime {
namespace {

// One state, x' = -a x + b u, y = x, driven by u = sin(w t) from t = 0.
StateSpace one_mode(double a, double b) {
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Constant(1, 1, -a);
  ss.B = Eigen::MatrixXd::Constant(1, 1, b);
  ss.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  ss.D = Eigen::MatrixXd::Zero(1, 1);
  ss.D1 = Eigen::MatrixXd::Zero(1, 1);
  ss.state_names = {"x"};
  ss.input_names = {"u"};
  ss.output_names = {"y"};
  return ss;
}

InputHistory sine_from_zero(double w, double step, double duration) {
  const auto n = static_cast<Eigen::Index>(std::round(duration / step)) + 1;
  InputHistory h;
  h.step = step;
  h.u.resize(1, n);
  h.du.resize(1, n);
  h.du_left.resize(1, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * step;
    h.u(0, k) = std::sin(w * t);
    h.du(0, k) = w * std::cos(w * t);
    h.du_left(0, k) = k == 0 ? 0.0 : h.du(0, k);  // the sine starts at t = 0: a kink in u
  }
  return h;
}

// The exact response x(t) = b/(a^2+w^2) (a sin wt - w cos wt + w e^{-at}) and its extremes,
// located by a dense scan refined with golden-section search.
struct Extremes {
  double max, min;
};
Extremes analytic_extremes(double a, double b, double w, double duration) {
  const double k = b / (a * a + w * w);
  auto x = [&](double t) {
    return k * (a * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-a * t));
  };
  auto refine = [&](double lo, double hi, double sign) {
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 200; ++i) {
      const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
      if (sign * x(m1) > sign * x(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    return x(0.5 * (lo + hi));
  };
  const int n = 200000;
  const double dt = duration / n;
  double hi = 0.0, lo = 0.0;
  for (int i = 1; i < n; ++i) {
    const double t = i * dt;
    const double y0 = x(t - dt), y1 = x(t), y2 = x(t + dt);
    if (y1 >= y0 && y1 >= y2) hi = std::max(hi, refine(t - dt, t + dt, 1.0));
    if (y1 <= y0 && y1 <= y2) lo = std::min(lo, refine(t - dt, t + dt, -1.0));
  }
  return {hi, lo};
}

TEST(ContinuousPeak, OneModeExtremesMatchTheAnalyticResponseBetweenSamples) {
  const double a = 0.5, b = 2.0, w = 2.0 * std::numbers::pi, duration = 3.0;
  const StateSpace ss = one_mode(a, b);
  const Extremes exact = analytic_extremes(a, b, w, duration);
  for (const double h : {1e-2, 2e-3}) {
    const InputHistory in = sine_from_zero(w, h, duration);
    const Discretisation disc = discretise(ss, h, HoldOrder::kCubicHermite, {0});
    const ChannelInput ch = make_channel_input(in, 0, HoldOrder::kCubicHermite);
    ChannelWorkspace ws;
    const ChannelResult r = run_channel(disc, 0, make_channel_output(ss, 0, 0), ch, ws);
    EXPECT_NEAR(r.max, exact.max, 1e-6 * exact.max) << "h = " << h;
    EXPECT_NEAR(r.min, exact.min, 1e-6 * std::abs(exact.min)) << "h = " << h;
  }
}

TEST(ContinuousPeak, SampledExtremesAloneWouldMissTheInterSamplePeak) {
  // The refinement is what makes the test above pass: the best sample is (w h)^2/8 low.
  const double a = 0.5, b = 2.0, w = 2.0 * std::numbers::pi, h = 1e-2;
  const StateSpace ss = one_mode(a, b);
  const Extremes exact = analytic_extremes(a, b, w, 3.0);
  const InputHistory in = sine_from_zero(w, h, 3.0);
  const Discretisation disc = discretise(ss, h, HoldOrder::kCubicHermite, {0});
  double sampled = 0.0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  const ChannelInput ch = make_channel_input(in, 0, HoldOrder::kCubicHermite);
  for (Eigen::Index k = 0; k + 1 < ch.num_samples; ++k) {
    sampled = std::max(sampled, x(0));
    x = disc.Phi * x;
    for (int j = 0; j < 4; ++j)
      x += disc.Gamma[j].col(0) * ch.coeffs[static_cast<std::size_t>(k * 4 + j)];
  }
  EXPECT_LT(sampled, exact.max * (1.0 - 1e-6));
}

TEST(ContinuousPeak, FeedthroughJumpCountsBothOneSidedLimits) {
  // y = u' of a half-sine bump: at its end the rate jumps from -A to 0, and the left limit -A
  // is the minimum (a sample takes the right-hand value 0).
  StateSpace ss = one_mode(1.0, 0.0);
  ss.C.setZero();
  ss.D1(0, 0) = 1.0;
  const double h = 1e-3, height = 0.05, length = 1.0, speed = 10.0;
  const double A = height * std::numbers::pi * speed / length;
  const auto n = static_cast<Eigen::Index>(std::round(1.0 / h)) + 1;
  InputHistory in;
  in.step = h;
  in.u = Eigen::MatrixXd::Zero(1, n);
  in.du = Eigen::MatrixXd::Zero(1, n);
  in.du_left = Eigen::MatrixXd::Zero(1, n);
  for (Eigen::Index k = 500; k <= 600; ++k) {  // the bump from 0.5 s to 0.6 s
    const double ph = static_cast<double>(k - 500) / 100.0;
    in.u(0, k) = k == 600 ? 0.0 : height * std::sin(std::numbers::pi * ph);
    in.du(0, k) = k == 600 ? 0.0 : A * std::cos(std::numbers::pi * ph);
    in.du_left(0, k) = k == 500 ? 0.0 : A * std::cos(std::numbers::pi * ph);
  }
  const Discretisation disc = discretise(ss, h, HoldOrder::kCubicHermite, {0});
  const ChannelInput ch = make_channel_input(in, 0, HoldOrder::kCubicHermite);
  ChannelWorkspace ws;
  const ChannelResult r = run_channel(disc, 0, make_channel_output(ss, 0, 0), ch, ws);
  EXPECT_NEAR(r.max, A, 1e-12 * A);
  EXPECT_NEAR(r.min, -A, 1e-12 * A);
}

// J and the peak roll of the design cost at two steps, 1 ms and 0.1 ms.
void expect_step_independent(const StateSpace& ss, const char* what) {
  const auto p = VehicleParameters::defaults();
  CostOptions coarse, fine;
  fine.step = coarse.step / 10.0;
  const CostResult a = CostEvaluator(p, coarse).evaluate(ss);
  const CostResult b = CostEvaluator(p, fine).evaluate(ss);
  ASSERT_TRUE(a.ok() && b.ok()) << what;
  EXPECT_NEAR(a.J, b.J, 1e-6 * b.J) << what;
  EXPECT_NEAR(a.peak_roll, b.peak_roll, 1e-6 * b.peak_roll) << what;
}

TEST(ContinuousPeak, DesignCostDoesNotDependOnTheStep) {
  const auto p = VehicleParameters::defaults();
  expect_step_independent(half_car_state_space(p, benchmark_branch(p), benchmark_branch(p)),
                          "benchmark");
  const auto n12 = testing::n12_branch(p.C_A);
  expect_step_independent(half_car_state_space(p, n12, n12), "N12");
  // A series inertance: F_R has a feedthrough D1 z_r' that jumps at the bump's edges.
  const auto n2 = testing::n2_branch(p.C_A);
  expect_step_independent(half_car_state_space(p, n2, n2), "N2");
}

}  // namespace
}  // namespace hisnet::runtime
