// The gradients of a channel's continuous-time extremes (docs/MODEL.md §10.1) equal central
// differences of run_channel's values, on a 2-DOF mass-spring-damper whose parameters enter
// A, B, C, D and D1 (D1 != 0: the output jumps where the input rate does, at the bump edges).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "runtime/errors.h"
#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/input_history.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/sensitivity_channel.h"
#include "runtime/numerics/sensitivity_discretisation.h"
#include "runtime/numerics/state_space_derivative.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

// p = (k1, k2, c2, m2, d, d1); m1 = 1. States [q1, q2, v1, v2]; the road u acts through k1 on
// mass 1; y = k2 (q1 - q2) + c2 (v1 - v2) + d u + d1 u' (the suspension force plus two
// feedthroughs).
constexpr int kParams = 6;
using Params = Eigen::Matrix<double, kParams, 1>;

StateSpace two_mass(const Params& p) {
  const double k1 = p(0), k2 = p(1), c2 = p(2), m2 = p(3);
  StateSpace ss;
  ss.A.resize(4, 4);
  ss.A << 0, 0, 1, 0,  //
      0, 0, 0, 1,      //
      -(k1 + k2), k2, -c2, c2, k2 / m2, -k2 / m2, c2 / m2, -c2 / m2;
  ss.B = Eigen::MatrixXd::Zero(4, 1);
  ss.B(2, 0) = k1;
  ss.C.resize(1, 4);
  ss.C << k2, -k2, c2, -c2;
  ss.D = Eigen::MatrixXd::Constant(1, 1, p(4));
  ss.D1 = Eigen::MatrixXd::Constant(1, 1, p(5));
  ss.state_names = {"q1", "q2", "v1", "v2"};
  ss.input_names = {"u"};
  ss.output_names = {"y"};
  return ss;
}

// The analytic derivatives of two_mass with respect to each parameter.
std::vector<StateSpaceDerivative> two_mass_derivatives(const Params& p) {
  const double m2 = p(3);
  const StateSpace ss = two_mass(p);
  std::vector<StateSpaceDerivative> d(kParams);
  for (auto& di : d) {
    di.A = Eigen::MatrixXd::Zero(4, 4);
    di.B = Eigen::MatrixXd::Zero(4, 1);
    di.C = Eigen::MatrixXd::Zero(1, 4);
    di.D = Eigen::MatrixXd::Zero(1, 1);
    di.D1 = Eigen::MatrixXd::Zero(1, 1);
  }
  d[0].A(2, 0) = -1.0;  // k1
  d[0].B(2, 0) = 1.0;
  d[1].A.row(2) << -1, 1, 0, 0;  // k2
  d[1].A.row(3) << 1 / m2, -1 / m2, 0, 0;
  d[1].C << 1, -1, 0, 0;
  d[2].A.row(2) << 0, 0, -1, 1;  // c2
  d[2].A.row(3) << 0, 0, 1 / m2, -1 / m2;
  d[2].C << 0, 0, 1, -1;
  d[3].A.row(3) = -ss.A.row(3) / m2;  // m2
  d[4].D(0, 0) = 1.0;                 // d
  d[5].D1(0, 0) = 1.0;                // d1
  return d;
}

// A half-sine bump of height 0.05 from sample 50 for 50 samples (kinks of u on samples), 2 s
// at h = 2 ms.
constexpr double kStep = 2e-3;
ChannelInput bump_input() {
  const Eigen::Index n = 1001, k0 = 50, len = 50;
  InputHistory h;
  h.step = kStep;
  h.u = Eigen::MatrixXd::Zero(1, n);
  h.du = Eigen::MatrixXd::Zero(1, n);
  h.du_left = Eigen::MatrixXd::Zero(1, n);
  const double w = std::numbers::pi / (static_cast<double>(len) * kStep), height = 0.05;
  for (Eigen::Index k = k0; k <= k0 + len; ++k) {
    const double phase = std::numbers::pi * static_cast<double>(k - k0) / static_cast<double>(len);
    h.u(0, k) = k == k0 + len ? 0.0 : height * std::sin(phase);
    if (k < k0 + len) h.du(0, k) = height * w * std::cos(phase);
    if (k > k0) h.du_left(0, k) = height * w * std::cos(phase);
  }
  return make_channel_input(h, 0, HoldOrder::kCubicHermite);
}

ChannelResult values(const Params& p, const ChannelInput& input) {
  const StateSpace ss = two_mass(p);
  ChannelWorkspace ws;
  return run_channel(discretise(ss, kStep, HoldOrder::kCubicHermite), 0,
                     make_channel_output(ss, 0, 0), input, ws);
}

SensitivityChannelResult gradients(const Params& p, const ChannelInput& input,
                                   SensitivityBlocks blocks = SensitivityBlocks::kPerParameter) {
  const StateSpace ss = two_mass(p);
  const std::vector<StateSpaceDerivative> d = two_mass_derivatives(p);
  SensitivityWorkspace ws;
  return run_channel_with_sensitivities(
      discretise_with_sensitivities(ss, d, kStep, HoldOrder::kCubicHermite, {}, blocks), 0,
      make_sensitivity_channel_output(ss, d, 0, 0), input, ws, true);
}

// Richardson-extrapolated central difference (steps delta and delta/2, error O(delta^4)) of
// max, min and rms with respect to parameter i.
struct Differences {
  double max, min, rms;
};
Differences central_differences(const Params& p, int i, const ChannelInput& input) {
  auto diff = [&](double delta) {
    Params hi = p, lo = p;
    hi(i) += delta;
    lo(i) -= delta;
    const ChannelResult a = values(hi, input), b = values(lo, input);
    return Differences{(a.max - b.max) / (2 * delta), (a.min - b.min) / (2 * delta),
                       (a.rms - b.rms) / (2 * delta)};
  };
  const double delta = 1e-4 * std::abs(p(i));
  const Differences d1 = diff(delta), d2 = diff(delta / 2);
  return {(4 * d2.max - d1.max) / 3, (4 * d2.min - d1.min) / 3, (4 * d2.rms - d1.rms) / 3};
}

// |g - fd| relative to |fd|, or to a floor of 1e-3 |value|/|p_i| for components whose
// log-sensitivity p_i dV/dp_i is below 1e-3 |V| (e.g. exactly 0: the leading-edge jump
// d1 u'(t_0+) depends on d1 only).
double relative_error(double g, double fd, double value, double p) {
  return std::abs(g - fd) / std::max(std::abs(fd), 1e-3 * std::abs(value) / std::abs(p));
}

Params random_point(std::mt19937_64& rng, double d, double d1) {
  std::uniform_real_distribution<double> f(-0.3, 0.3);
  Params p;
  p << 400.0, 100.0, 4.0, 2.0, d, d1;
  for (int i = 0; i < kParams; ++i) p(i) *= std::exp(f(rng));
  return p;
}

// Gradients of max, min (and rms) against differences at seeded random points; returns the
// worst relative error and records the locations seen.
double check_points(double d, double d1, int points, std::vector<ExtremumLocation::Kind>& kinds) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  const ChannelInput input = bump_input();
  double worst = 0.0;
  for (int point = 0; point < points; ++point) {
    const Params p = random_point(rng, d, d1);
    const SensitivityChannelResult g = gradients(p, input);
    const ChannelResult v = values(p, input);
    kinds.push_back(g.at_max.kind);
    kinds.push_back(g.at_min.kind);
    for (int i = 0; i < kParams; ++i) {
      const Differences fd = central_differences(p, i, input);
      const double e_max = relative_error(g.d_max(i), fd.max, v.max, p(i));
      const double e_min = relative_error(g.d_min(i), fd.min, v.min, p(i));
      const double e_rms = relative_error(g.d_rms(i), fd.rms, v.rms, p(i));
      EXPECT_LT(e_max, 1e-6) << "d max/dp" << i << " = " << g.d_max(i) << ", differences " << fd.max
                             << ", point " << point << hisnet::testing::seed_note(seed);
      EXPECT_LT(e_min, 1e-6) << "d min/dp" << i << " = " << g.d_min(i) << ", differences " << fd.min
                             << ", point " << point << hisnet::testing::seed_note(seed);
      EXPECT_LT(e_rms, 1e-6) << "d rms/dp" << i << " = " << g.d_rms(i) << ", differences " << fd.rms
                             << ", point " << point << hisnet::testing::seed_note(seed);
      worst = std::max({worst, e_max, e_min, e_rms});
    }
  }
  return worst;
}

bool seen(const std::vector<ExtremumLocation::Kind>& kinds, ExtremumLocation::Kind k) {
  return std::find(kinds.begin(), kinds.end(), k) != kinds.end();
}

TEST(SensitivityChannel, GradientOfInterSampleExtremaEqualsCentralDifferences) {
  // A small d1: the extremes are stationary points between samples.
  std::vector<ExtremumLocation::Kind> kinds;
  const double worst = check_points(10.0, 0.05, 5, kinds);
  std::printf("inter-sample extremes: worst relative error %.2e\n", worst);
  EXPECT_TRUE(seen(kinds, ExtremumLocation::kInterSample));
}

TEST(SensitivityChannel, GradientOfOneSidedLimitsAtInputKinksEqualsCentralDifferences) {
  // A large d1: the output jumps by d1 u' at the bump edges, where max and min sit (t_0+,
  // falling since d u' < 0 there, and t_end-): the gradient is the same one-sided limit of
  // the sensitivity.
  std::vector<ExtremumLocation::Kind> kinds;
  const double worst = check_points(-10.0, 20.0, 5, kinds);
  std::printf("one-sided extremes: worst relative error %.2e\n", worst);
  EXPECT_TRUE(seen(kinds, ExtremumLocation::kSampleRight));
  EXPECT_TRUE(seen(kinds, ExtremumLocation::kSampleLeft));
}

TEST(SensitivityChannel, ValuesEqualRunChannel) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  const ChannelInput input = bump_input();
  for (int point = 0; point < 4; ++point) {
    const Params p =
        point % 2 == 0 ? random_point(rng, 10.0, 0.05) : random_point(rng, -10.0, 20.0);
    const ChannelResult v = values(p, input);
    const SensitivityChannelResult g = gradients(p, input);
    EXPECT_EQ(g.value.max, v.max) << hisnet::testing::seed_note(seed);
    EXPECT_EQ(g.value.min, v.min) << hisnet::testing::seed_note(seed);
    EXPECT_EQ(g.value.peak_abs, v.peak_abs) << hisnet::testing::seed_note(seed);
    EXPECT_EQ(g.value.rms, v.rms) << hisnet::testing::seed_note(seed);
    EXPECT_EQ(g.value.peak_index, v.peak_index) << hisnet::testing::seed_note(seed);
    EXPECT_TRUE(g.value.finite);
  }
}

TEST(SensitivityChannel, StackedAndPerParameterExponentialsAgree) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  const ChannelInput input = bump_input();
  const Params p = random_point(rng, 10.0, 0.05);
  const SensitivityChannelResult a = gradients(p, input, SensitivityBlocks::kPerParameter);
  const SensitivityChannelResult b = gradients(p, input, SensitivityBlocks::kStacked);
  for (int i = 0; i < kParams; ++i) {
    EXPECT_NEAR(a.d_max(i), b.d_max(i), 1e-10 * a.d_max.norm()) << hisnet::testing::seed_note(seed);
    EXPECT_NEAR(a.d_min(i), b.d_min(i), 1e-10 * a.d_min.norm()) << hisnet::testing::seed_note(seed);
  }
}

TEST(SensitivityChannel, ExtremumAtRestHasZeroGradient) {
  // A zero input: the response stays at rest, max = min = 0 with gradient 0.
  const Params p = (Params() << 400.0, 100.0, 4.0, 2.0, 10.0, 0.05).finished();
  InputHistory h = zero_input_history(1, 101, kStep);
  const ChannelInput input = make_channel_input(h, 0, HoldOrder::kCubicHermite);
  const SensitivityChannelResult g = gradients(p, input);
  EXPECT_EQ(g.value.max, 0.0);
  EXPECT_EQ(g.at_max.kind, ExtremumLocation::kRest);
  EXPECT_TRUE(g.d_max.isZero(0.0));
  EXPECT_TRUE(g.d_min.isZero(0.0));
}

TEST(SensitivityChannel, MismatchedDerivativeShapesAreRejected) {
  const Params p = (Params() << 400.0, 100.0, 4.0, 2.0, 10.0, 0.05).finished();
  const StateSpace ss = two_mass(p);
  std::vector<StateSpaceDerivative> d = two_mass_derivatives(p);
  d[2].A = Eigen::MatrixXd::Zero(3, 4);
  EXPECT_THROW(validate_state_space_derivatives(ss, d), ModelError);
  EXPECT_THROW(discretise_with_sensitivities(ss, d, kStep, HoldOrder::kCubicHermite), ModelError);
}

}  // namespace
}  // namespace hisnet::runtime
