// The adjoint channel kernel (runtime/numerics/adjoint_channel.h) gives the same values,
// extremum locations and gradients as the forward-sensitivity kernel, on seeded random stable
// systems of 4 (generic kernel) and 8..12 states (the unrolled kernels), with a feedthrough
// D1 that puts the extremes on one-sided limits at the input's kinks or between samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "runtime/errors.h"
#include "runtime/numerics/adjoint_channel.h"
#include "runtime/numerics/input_history.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/sensitivity_channel.h"
#include "runtime/numerics/sensitivity_discretisation.h"
#include "runtime/numerics/state_space_derivative.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

constexpr double kStep = 2e-3;
constexpr int kParams = 5;

// A stable random system: A = -a I + S + small noise (S skew: oscillatory modes), one input,
// one output with feedthroughs d and d1.
StateSpace random_system(std::mt19937_64& rng, int n, double d, double d1) {
  std::normal_distribution<double> g(0.0, 1.0);
  StateSpace ss;
  Eigen::MatrixXd S(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) S(i, j) = g(rng);
  }
  ss.A =
      -3.0 * Eigen::MatrixXd::Identity(n, n) + 20.0 * (S - S.transpose()) / std::sqrt(n) + 0.3 * S;
  ss.B = Eigen::MatrixXd(n, 1);
  ss.C = Eigen::MatrixXd(1, n);
  for (int i = 0; i < n; ++i) {
    ss.B(i, 0) = 50.0 * g(rng);
    ss.C(0, i) = g(rng);
  }
  ss.D = Eigen::MatrixXd::Constant(1, 1, d);
  ss.D1 = Eigen::MatrixXd::Constant(1, 1, d1);
  for (int i = 0; i < n; ++i) ss.state_names.push_back("x" + std::to_string(i));
  ss.input_names = {"u"};
  ss.output_names = {"y"};
  return ss;
}

std::vector<StateSpaceDerivative> random_derivatives(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<StateSpaceDerivative> out(kParams);
  for (std::size_t p = 0; p < out.size(); ++p) {
    StateSpaceDerivative& d = out[p];
    d.A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
    d.B = Eigen::MatrixXd::NullaryExpr(n, 1, [&] { return 10.0 * g(rng); });
    d.C = Eigen::MatrixXd::NullaryExpr(1, n, [&] { return g(rng); });
    d.D = Eigen::MatrixXd::Constant(1, 1, g(rng));
    d.D1 = Eigen::MatrixXd::Constant(1, 1, 0.01 * g(rng));
  }
  out[3].A.setZero();  // a parameter that moves only the output row and feedthroughs
  out[3].B.setZero();
  return out;
}

// A half-sine bump of height 0.05 from sample 50 for 50 samples, 1 s at h = 2 ms.
ChannelInput bump_input() {
  const Eigen::Index n = 501, k0 = 50, len = 50;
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

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(b.lpNorm<Eigen::Infinity>(), 1e-300);
}

// Forward and adjoint gradients at `points` seeded systems of n states; returns the worst
// relative difference and records where the extremes were.
double compare(int n, double d, double d1, int points, std::vector<ExtremumLocation::Kind>& kinds) {
  const auto seed = hisnet::testing::test_seed() + static_cast<std::uint64_t>(n);
  std::mt19937_64 rng(seed);
  const ChannelInput input = bump_input();
  SensitivityWorkspace fw;
  AdjointWorkspace aw;  // reused across sizes and points, as in the design loop
  double worst = 0.0;
  for (int point = 0; point < points; ++point) {
    const StateSpace ss = random_system(rng, n, d, d1);
    const std::vector<StateSpaceDerivative> der = random_derivatives(rng, n);
    const SensitivityDiscretisation disc =
        discretise_with_sensitivities(ss, der, kStep, HoldOrder::kCubicHermite);
    const SensitivityChannelOutput out = make_sensitivity_channel_output(ss, der, 0, 0);
    const SensitivityChannelResult f = run_channel_with_sensitivities(disc, 0, out, input, fw);
    const SensitivityChannelResult a = run_channel_with_adjoint(disc, 0, out, input, aw);
    const std::string where = "n = " + std::to_string(n) + ", point " + std::to_string(point) +
                              hisnet::testing::seed_note(seed);
    EXPECT_TRUE(f.value.finite && a.value.finite) << where;
    if (!f.value.finite || !a.value.finite) continue;
    EXPECT_EQ(a.value.max, f.value.max) << where;
    EXPECT_EQ(a.value.min, f.value.min) << where;
    EXPECT_EQ(a.value.peak_abs, f.value.peak_abs) << where;
    EXPECT_EQ(a.value.peak_index, f.value.peak_index) << where;
    EXPECT_EQ(a.at_max.kind, f.at_max.kind) << where;
    EXPECT_EQ(a.at_max.sample, f.at_max.sample) << where;
    EXPECT_EQ(a.at_min.kind, f.at_min.kind) << where;
    EXPECT_EQ(a.at_min.sample, f.at_min.sample) << where;
    EXPECT_TRUE(a.d_rms.size() == 0) << where;
    const double e = std::max(relative(a.d_max, f.d_max), relative(a.d_min, f.d_min));
    EXPECT_LT(e, 1e-10) << "adjoint d_max " << a.d_max.transpose() << " forward "
                        << f.d_max.transpose() << "; adjoint d_min " << a.d_min.transpose()
                        << " forward " << f.d_min.transpose() << ", " << where;
    worst = std::max(worst, e);
    kinds.push_back(f.at_max.kind);
    kinds.push_back(f.at_min.kind);
  }
  return worst;
}

bool seen(const std::vector<ExtremumLocation::Kind>& kinds, ExtremumLocation::Kind k) {
  return std::find(kinds.begin(), kinds.end(), k) != kinds.end();
}

TEST(AdjointChannel, GradientOfInterSampleExtremaEqualsForwardSensitivities) {
  std::vector<ExtremumLocation::Kind> kinds;
  double worst = 0.0;
  for (int n : {4, 8, 9, 10, 11, 12}) worst = std::max(worst, compare(n, 0.5, 0.0, 4, kinds));
  std::printf("inter-sample extremes: worst relative difference %.2e\n", worst);
  EXPECT_TRUE(seen(kinds, ExtremumLocation::kInterSample));
}

TEST(AdjointChannel, GradientOfOneSidedLimitsEqualsForwardSensitivities) {
  // A large d1: the output jumps by d1 u' at the bump's edges, where the extremes sit.
  std::vector<ExtremumLocation::Kind> kinds;
  double worst = 0.0;
  for (int n : {4, 8, 12}) worst = std::max(worst, compare(n, 0.0, 50.0, 4, kinds));
  std::printf("one-sided extremes: worst relative difference %.2e\n", worst);
  EXPECT_TRUE(seen(kinds, ExtremumLocation::kSampleRight));
  EXPECT_TRUE(seen(kinds, ExtremumLocation::kSampleLeft));
}

TEST(AdjointChannel, ExtremumAtRestHasZeroGradient) {
  std::mt19937_64 rng(hisnet::testing::test_seed());
  const StateSpace ss = random_system(rng, 8, 0.5, 0.0);
  const std::vector<StateSpaceDerivative> der = random_derivatives(rng, 8);
  const ChannelInput input =
      make_channel_input(zero_input_history(1, 101, kStep), 0, HoldOrder::kCubicHermite);
  AdjointWorkspace aw;
  const SensitivityChannelResult a = run_channel_with_adjoint(
      discretise_with_sensitivities(ss, der, kStep, HoldOrder::kCubicHermite), 0,
      make_sensitivity_channel_output(ss, der, 0, 0), input, aw);
  EXPECT_EQ(a.value.max, 0.0);
  EXPECT_EQ(a.at_max.kind, ExtremumLocation::kRest);
  EXPECT_TRUE(a.d_max.isZero(0.0));
  EXPECT_TRUE(a.d_min.isZero(0.0));
}

TEST(AdjointChannel, MismatchedPiecesAreRejected) {
  std::mt19937_64 rng(hisnet::testing::test_seed());
  const StateSpace ss = random_system(rng, 8, 0.5, 0.0);
  const std::vector<StateSpaceDerivative> der = random_derivatives(rng, 8);
  const SensitivityDiscretisation disc =
      discretise_with_sensitivities(ss, der, kStep, HoldOrder::kCubicHermite);
  SensitivityChannelOutput out = make_sensitivity_channel_output(ss, der, 0, 0);
  AdjointWorkspace aw;
  EXPECT_THROW(run_channel_with_adjoint(disc, 1, out, bump_input(), aw), ModelError);  // column
  out.sensitivity.pop_back();
  EXPECT_THROW(run_channel_with_adjoint(disc, 0, out, bump_input(), aw), ModelError);
}

}  // namespace
}  // namespace hisnet::runtime
