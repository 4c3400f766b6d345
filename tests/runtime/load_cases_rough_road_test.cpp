#include "runtime/load_cases/rough_road.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "runtime/errors.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

// Variance over the first T/h samples: exactly one period of every component.
double period_variance(const Eigen::RowVectorXd& x, Eigen::Index period) {
  const Eigen::RowVectorXd y = x.head(period);
  const double mean = y.mean();
  return (y.array() - mean).square().sum() / static_cast<double>(period);
}

TEST(RoughRoad, ClassPsdFollowsTheIsoTable) {
  EXPECT_DOUBLE_EQ(road_class_psd(RoadClass::kA), 16e-6);
  EXPECT_DOUBLE_EQ(road_class_psd(RoadClass::kC), 256e-6);
  EXPECT_DOUBLE_EQ(road_class_psd(RoadClass::kH), 262144e-6);
  EXPECT_EQ(parse_road_class("c"), RoadClass::kC);
  try {
    parse_road_class("Z");
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: A, B, C, D, E, F, G, H"), std::string::npos);
  }
}

TEST(RoughRoad, ProfileVarianceMatchesThePsdIntegral) {
  const RoughRoad road;  // class C, 20 m/s, 10 s
  const double G0 = 256e-6, n0 = 0.1;
  const double integral = G0 * n0 * n0 * (1.0 / 0.011 - 1.0 / 2.83);
  EXPECT_NEAR(road.variance(), integral, 1e-12 * integral);
  const InputHistory h = road.input_history(1e-3);
  ASSERT_EQ(h.num_samples(), 10001);
  for (const int row : {half_car::kZrL, half_car::kZrR}) {
    EXPECT_NEAR(period_variance(h.u.row(row), 10000), integral, 1e-9 * integral);
  }
}

TEST(RoughRoad, RateVarianceMatchesTheVelocityPsdIntegral) {
  const RoughRoad road;
  const double v = 20.0, G0 = 256e-6, n0 = 0.1;
  // var(z') = v^2 int (2 pi n)^2 G(n) dn = v^2 (2 pi n0)^2 G0 (n_max - n_min).
  const double integral = v * v * std::pow(2.0 * std::numbers::pi * n0, 2) * G0 * (2.83 - 0.011);
  const InputHistory h = road.input_history(1e-3);
  EXPECT_NEAR(period_variance(h.du.row(half_car::kZrL), 10000), integral, 1e-3 * integral);
}

TEST(RoughRoad, SameSeedReproducesAndAnotherSeedDiffers) {
  RoughRoadOptions o;
  o.seed = 42;
  const InputHistory a = RoughRoad(o).input_history(1e-3);
  const InputHistory b = RoughRoad(o).input_history(1e-3);
  EXPECT_TRUE((a.u.array() == b.u.array()).all());
  o.seed = 43;
  const InputHistory c = RoughRoad(o).input_history(1e-3);
  EXPECT_GT((a.u - c.u).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(RoughRoad, LeftAndRightTracksAreIndependent) {
  const RoughRoad road;
  const InputHistory h = road.input_history(1e-3);
  EXPECT_GT((h.u.row(0) - h.u.row(1)).cwiseAbs().maxCoeff(), 1e-3);
  int equal_phases = 0;
  for (const auto& c : road.components()) equal_phases += c.phase_left == c.phase_right;
  EXPECT_EQ(equal_phases, 0);
  EXPECT_TRUE(h.u.row(half_car::kMx).isZero(0.0));
}

TEST(RoughRoad, SampledHistoryMatchesDirectEvaluation) {
  const RoughRoad road;
  const InputHistory h = road.input_history(1e-3);
  for (const Eigen::Index k : {0, 255, 256, 511, 7777, 10000}) {
    const double t = k * 1e-3;
    EXPECT_NEAR(h.u(0, k), road.profile(0, t), 1e-12);
    EXPECT_NEAR(h.du(1, k), road.rate(1, t), 1e-10);
  }
}

TEST(RoughRoad, InvalidOptionsNameTheOption) {
  RoughRoadOptions o;
  o.n_max = 0.005;
  try {
    RoughRoad road(o);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(std::string(e.what()),
              "rough_road.n_max = 0.005 is out of range (0.011, 100] (cycle/m)");
  }
}

}  // namespace
}  // namespace hisnet::runtime
