// The design cost's exact gradient end to end (point_cost.h evaluate_point_with_gradient): element
// values -> generated branch Jacobian -> state-space derivatives -> sensitivities through the
// simulation -> the gradient of each extremum, against central differences of evaluate_point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/optimization/point_cost.h"
#include "tests/runtime/test_networks.h"

namespace hisnet::optimization {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;

struct Values {
  double force_max, force_min, roll_max, roll_min;
};

Values values_at(const NetworkModel& m, const VehicleParameters& v, const DesignEvaluator& e,
                 const std::vector<double>& x) {
  runtime::ChannelWorkspace ws;
  const PointCost c = evaluate_point(m, v, e, x, ws, 1e6);
  EXPECT_TRUE(c.ok) << c.message;
  return {c.force_max, c.force_min, c.roll_max, c.roll_min};
}

TEST(PointGradient, MatchesCentralDifferencesForTheCheckedInModels) {
  const auto vehicle = VehicleParameters::defaults();
  const DesignEvaluator evaluator(vehicle, runtime::CostOptions{});
  const std::uint64_t seed = 4;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> spread(-0.3, 0.3);
  // Near the study's optima (docs/BENCHMARKS.md), where the gradient matters.
  const std::vector<std::pair<std::string, std::vector<double>>> points = {
      {"N17", {6.2e8, 9.0e7, 5.0e-10, 1.5e-9}},
      {"N15", {7.5e8, 6.8e5, 4.1e-10, 1.6e-9}},
      {"N13", {7.6e8, 7.3e5, 4.2e-10, 1.6e-9}},
      {"N12", {1.2e5, 1.1e8, 9.2e-10, 4.7e-10}},
      {"N9", {1.1e8, 9.2e-10, 4.7e-10}},
      {"N7", {7.3e8, 4.2e-10, 1.6e-9}},
      {"N1", {3.0e8, 5.0e-10}}};
  for (const auto& [id, base] : points) {
    const NetworkModel m = NetworkModel::find_builtin(id);
    std::vector<double> x = base;
    for (double& xi : x) xi *= std::exp(spread(rng));
    runtime::SensitivityWorkspace ws;
    const PointCostGradient g = evaluate_point_with_gradient(m, vehicle, evaluator, x, ws, 1e6);
    ASSERT_TRUE(g.cost.ok) << id << ": " << g.cost.message;
    const Values at = values_at(m, vehicle, evaluator, x);
    EXPECT_NEAR(g.cost.force_max, at.force_max, 1e-9 * std::abs(at.force_max)) << id;
    EXPECT_NEAR(g.cost.roll_min, at.roll_min, 1e-9 * std::abs(at.roll_min)) << id;
    for (std::size_t j = 0; j < x.size(); ++j) {
      // d / d log x_j, Richardson-extrapolated central differences.
      auto diff = [&](double h) {
        std::vector<double> up = x, down = x;
        up[j] *= std::exp(h);
        down[j] *= std::exp(-h);
        const Values a = values_at(m, vehicle, evaluator, up);
        const Values b = values_at(m, vehicle, evaluator, down);
        return Values{(a.force_max - b.force_max) / (2 * h), (a.force_min - b.force_min) / (2 * h),
                      (a.roll_max - b.roll_max) / (2 * h), (a.roll_min - b.roll_min) / (2 * h)};
      };
      const Values d1 = diff(1e-4), d2 = diff(2e-4);
      auto rich = [](double a, double b) { return (4.0 * a - b) / 3.0; };
      const double fd[4] = {rich(d1.force_max, d2.force_max), rich(d1.force_min, d2.force_min),
                            rich(d1.roll_max, d2.roll_max), rich(d1.roll_min, d2.roll_min)};
      const double exact[4] = {g.d_force_max(static_cast<Eigen::Index>(j)) * x[j],
                               g.d_force_min(static_cast<Eigen::Index>(j)) * x[j],
                               g.d_roll_max(static_cast<Eigen::Index>(j)) * x[j],
                               g.d_roll_min(static_cast<Eigen::Index>(j)) * x[j]};
      // Scales: the value itself (a gradient that vanishes is compared absolutely).
      const double scale[4] = {std::abs(at.force_max), std::abs(at.force_min),
                               std::abs(at.roll_max), std::abs(at.roll_min)};
      const char* names[4] = {"force_max", "force_min", "roll_max", "roll_min"};
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(exact[k], fd[k], 1e-6 * scale[k])
            << id << " d " << names[k] << " / d log " << m.parameters()[j] << " (seed " << seed
            << ")";
      }
    }
  }
}

// On the rough road J is a stationary RMS (a Lyapunov solve) and its gradient an adjoint one:
// the same chain from the element values, checked the same way, for every road output.
TEST(PointGradient, TheRoughRoadRmsMatchesCentralDifferences) {
  const auto vehicle = VehicleParameters::defaults();
  const std::vector<std::pair<std::string, std::vector<double>>> points = {
      {"N17", {6.2e8, 9.0e7, 5.0e-10, 1.5e-9}}, {"N12", {1.2e5, 1.1e8, 9.2e-10, 4.7e-10}}};
  for (const auto output :
       {runtime::half_car::kZddS, runtime::half_car::kFtR, runtime::half_car::kDeltaR}) {
    runtime::CostOptions o;
    o.ride = runtime::RideCase::kRoughRoad;
    o.norm = runtime::CostNorm::kRms;
    o.output = output;
    const DesignEvaluator evaluator(vehicle, o);
    for (const auto& [id, x] : points) {
      const NetworkModel m = NetworkModel::find_builtin(id);
      runtime::SensitivityWorkspace ws;
      const PointCostGradient g = evaluate_point_with_gradient(m, vehicle, evaluator, x, ws, 1e6);
      ASSERT_TRUE(g.cost.ok) << id << ": " << g.cost.message;
      runtime::ChannelWorkspace cw;
      EXPECT_NEAR(g.cost.J, evaluate_point(m, vehicle, evaluator, x, cw, 1e6).J, 1e-12 * g.cost.J);
      for (std::size_t j = 0; j < x.size(); ++j) {
        const auto J_at = [&](double factor) {
          std::vector<double> y = x;
          y[j] *= factor;
          return evaluate_point(m, vehicle, evaluator, y, cw, 1e6).J;
        };
        const double h = 1e-5;  // in log x_j
        const double fd = (J_at(std::exp(h)) - J_at(std::exp(-h))) / (2 * h);
        EXPECT_NEAR(g.d_J(static_cast<Eigen::Index>(j)) * x[j], fd, 1e-6 * g.cost.J)
            << id << " " << runtime::half_car::kOutputNames[output] << " d J / d log "
            << m.parameters()[j];
        // The roll's extremes, from the fishhook's column discretised alone (channel 0).
        const auto roll_at = [&](double factor) {
          std::vector<double> y = x;
          y[j] *= factor;
          const PointCost c = evaluate_point(m, vehicle, evaluator, y, cw, 1e6);
          return std::pair{c.roll_max, c.roll_min};
        };
        const auto [up_max, up_min] = roll_at(std::exp(h));
        const auto [down_max, down_min] = roll_at(std::exp(-h));
        const double scale = g.cost.roll_max - g.cost.roll_min;
        EXPECT_NEAR(g.d_roll_max(static_cast<Eigen::Index>(j)) * x[j],
                    (up_max - down_max) / (2 * h), 1e-6 * scale)
            << id << " d roll_max / d log " << m.parameters()[j];
        EXPECT_NEAR(g.d_roll_min(static_cast<Eigen::Index>(j)) * x[j],
                    (up_min - down_min) / (2 * h), 1e-6 * scale)
            << id << " d roll_min / d log " << m.parameters()[j];
      }
    }
  }
}

// Damping within the Lyapunov solver's rounding though is_stable passes it (poles -2e-9 +-
// 300i beside -1e6): the design cost is not ok, with a message, and does not throw (a throw
// would fail the whole candidate, not this point).
TEST(PointGradient, ARoadModelTheLyapunovSolveCannotResolveIsNotOkAndDoesNotThrow) {
  namespace hc = runtime::half_car;
  const runtime::StateSpace ss = runtime::testing::nearly_lossless_half_car();
  runtime::CostOptions o;
  o.ride = runtime::RideCase::kRoughRoad;
  o.norm = runtime::CostNorm::kRms;
  o.output = hc::kZddS;
  const DesignEvaluator evaluator(VehicleParameters::defaults(), o);
  runtime::ChannelWorkspace cw;
  const DesignCost c = evaluator.evaluate(ss, cw);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.message.find("rough road"), std::string::npos) << c.message;
  runtime::StateSpaceDerivative zero{Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 3),
                                     Eigen::MatrixXd::Zero(9, 3), Eigen::MatrixXd::Zero(9, 3),
                                     Eigen::MatrixXd::Zero(9, 3)};
  runtime::SensitivityWorkspace sw;
  const DesignCostGradient g = evaluator.evaluate_with_gradient(ss, {zero}, sw);
  EXPECT_FALSE(g.cost.ok);
  EXPECT_NE(g.cost.message.find("rough road"), std::string::npos) << g.cost.message;
}

TEST(PointGradient, AModelWithoutABranchJacobianIsNotOkWithAMessage) {
  const NetworkModel b = NetworkModel::find_builtin("N7");
  const NetworkModel plain(b.id(), b.expr(), b.parameters(), nullptr, NetworkModel::builtin_host());
  const auto vehicle = VehicleParameters::defaults();
  const DesignEvaluator evaluator(vehicle, runtime::CostOptions{});
  runtime::SensitivityWorkspace ws;
  const PointCostGradient g =
      evaluate_point_with_gradient(plain, vehicle, evaluator, {7e8, 4e-10, 1.6e-9}, ws, 1e6);
  EXPECT_FALSE(g.cost.ok);
  EXPECT_NE(g.cost.message.find("no branch Jacobian"), std::string::npos) << g.cost.message;
}

}  // namespace
}  // namespace hisnet::optimization
