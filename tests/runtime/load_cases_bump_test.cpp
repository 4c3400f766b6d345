#include "runtime/load_cases/bump.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "runtime/errors.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

std::string option_error(const BumpOptions& o) {
  try {
    Bump bump(o);
  } catch (const OptionError& e) {
    return e.what();
  }
  return "(no OptionError)";
}

TEST(Bump, HalfSineHasPeakAtMidpoint) {
  const double h = BumpOptions{}.height;
  const Bump bump;
  const double mid = 0.5 + 0.5 * 1.0 / 10.0;
  EXPECT_DOUBLE_EQ(bump.profile(mid), h);
  EXPECT_NEAR(bump.rate(mid), 0.0, 1e-14);
  EXPECT_LT(bump.profile(mid - 0.01), h);
  EXPECT_LT(bump.profile(mid + 0.01), h);
}

// docs/MODEL.md §5.1: 25 mm, so that the linear benchmark's tyre keeps contact.
TEST(Bump, DefaultHeightIs25Millimetres) { EXPECT_EQ(BumpOptions{}.height, 0.025); }

TEST(Bump, IsFlatOutsideTheBump) {
  const Bump bump;
  EXPECT_EQ(bump.profile(0.0), 0.0);
  EXPECT_EQ(bump.profile(0.5), 0.0);
  EXPECT_EQ(bump.profile(0.6), 0.0);
  EXPECT_EQ(bump.profile(2.0), 0.0);
  EXPECT_DOUBLE_EQ(bump.end_time(), 0.6);
}

TEST(Bump, RateIsTheAnalyticDerivative) {
  const Bump bump;
  for (const double t : {0.51, 0.53, 0.55, 0.577, 0.599}) {
    const double e = 1e-7;
    const double fd = (bump.profile(t + e) - bump.profile(t - e)) / (2.0 * e);
    EXPECT_NEAR(bump.rate(t), fd, 1e-6 * std::abs(bump.rate(0.5))) << t;
  }
}

TEST(Bump, OneSidedRatesDifferOnlyAtTheEdges) {
  const double h = BumpOptions{}.height;
  const Bump bump;
  const double slope = h * std::numbers::pi * 10.0 / 1.0;
  EXPECT_DOUBLE_EQ(bump.rate(0.5), slope);  // entering: right-sided slope
  EXPECT_EQ(bump.rate_left(0.5), 0.0);
  EXPECT_EQ(bump.rate(0.6), 0.0);  // leaving
  EXPECT_DOUBLE_EQ(bump.rate_left(0.6), -slope);
  EXPECT_EQ(bump.rate(0.55), bump.rate_left(0.55));
}

TEST(Bump, InputHistoryDrivesOnlyTheChosenWheel) {
  const double height = BumpOptions{}.height;
  BumpOptions o;
  o.wheel = Wheel::kLeft;
  const InputHistory h = Bump(o).input_history(1e-3);
  EXPECT_EQ(h.num_samples(), 3001);
  EXPECT_DOUBLE_EQ(h.u(half_car::kZrL, 550), height);
  EXPECT_TRUE(h.u.row(half_car::kZrR).isZero(0.0));
  EXPECT_TRUE(h.u.row(half_car::kMx).isZero(0.0));
  EXPECT_DOUBLE_EQ(h.du(half_car::kZrL, 500), height * std::numbers::pi * 10.0);
  EXPECT_EQ(h.du_left(half_car::kZrL, 500), 0.0);
}

TEST(Bump, InvalidOptionsNameTheOptionAndRange) {
  BumpOptions o;
  o.speed = 0.0;
  EXPECT_EQ(option_error(o), "bump.speed = 0 is out of range (0, 100] (m/s)");
  o = BumpOptions();
  o.duration = 0.55;
  EXPECT_EQ(option_error(o), "bump.duration = 0.55 is out of range [0.6, 1000] (s)");
  o = BumpOptions();
  o.speed = 1e-300;  // the crossing would outlast the longest window: the speed is named
  EXPECT_EQ(option_error(o).rfind("bump.speed = 1e-300 is out of range [0.0010005", 0), 0u)
      << option_error(o);
  o = BumpOptions();
  o.height = -0.1;
  EXPECT_NE(option_error(o).find("bump.height = -0.1"), std::string::npos);
  EXPECT_THROW(Bump().input_history(0.0), OptionError);
}

}  // namespace
}  // namespace hisnet::runtime
