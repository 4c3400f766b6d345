#include "runtime/load_cases/fishhook.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "runtime/errors.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

constexpr double kG = 9.80665;

TEST(BicycleModel, SteadyStateNumbersMatchModelMd) {
  const BicycleModel bike;
  EXPECT_NEAR(bike.understeer_gradient(), 2.2e-3, 0.05e-3);  // 2.183e-3 rad/(m/s^2)
  EXPECT_NEAR(bike.steady_state_gain(), 131.8, 0.05);        // (m/s^2)/rad
  const double U = 22.35, L = 2.7;
  EXPECT_NEAR(bike.steady_state_gain(), U * U / (L + bike.understeer_gradient() * U * U), 1e-9);
  const Fishhook hook;
  const double road_deg = hook.reference_handwheel_angle_deg() / 16.0;
  EXPECT_NEAR(road_deg, 1.28, 0.005);
  EXPECT_NEAR(hook.reference_handwheel_angle_deg(), 20.5, 0.05);
  EXPECT_NEAR(hook.amplitude_deg(), 133.0, 0.5);
}

TEST(BicycleModel, YawRateFollowsKinematicsInSteadyState) {
  // Steady cornering: a_y = U r (v_y' = 0).
  const BicycleModel bike;
  const Eigen::Vector2d x = -bike.A().partialPivLu().solve(bike.B() * 0.01);
  EXPECT_NEAR(bike.lateral_acceleration(x, 0.01), bike.options().speed * x(1), 1e-12);
}

TEST(Fishhook, HandwheelProfileFollowsNhtsaTiming) {
  const Fishhook hook;
  const double A = hook.amplitude_deg();
  const auto& b = hook.breakpoints();
  EXPECT_DOUBLE_EQ(b[0], 0.5);
  EXPECT_NEAR(b[1] - b[0], A / 720.0, 1e-12);
  EXPECT_NEAR(b[2] - b[1], 0.25, 1e-12);
  EXPECT_NEAR(b[3] - b[2], 2.0 * A / 720.0, 1e-12);
  EXPECT_NEAR(b[4] - b[3], 3.0, 1e-12);
  EXPECT_NEAR(b[5] - b[4], A / 720.0, 1e-12);
  EXPECT_EQ(hook.handwheel_angle(0.2), 0.0);
  EXPECT_NEAR(hook.handwheel_angle(b[1]), A, 1e-9);
  EXPECT_NEAR(hook.handwheel_angle(0.5 * (b[3] + b[4])), -A, 1e-9);
  EXPECT_NEAR(hook.handwheel_angle(7.0), 0.0, 1e-12);
  EXPECT_EQ(hook.handwheel_rate(b[1], false), 0.0);
  EXPECT_EQ(hook.handwheel_rate(b[1], true), 720.0);
  EXPECT_NEAR(hook.road_wheel_angle(b[1]), A / 16.0 * std::numbers::pi / 180.0, 1e-12);
}

TEST(Fishhook, ExactBicycleIntegrationMatchesFineRungeKutta) {
  const Fishhook hook;
  const BicycleModel& bike = hook.bicycle();
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  const double h = 1e-5;
  auto f = [&](double t, const Eigen::Vector2d& y) {
    return Eigen::Vector2d(bike.A() * y + bike.B() * hook.road_wheel_angle(t));
  };
  // RK4 with breakpoints on the grid up to rounding (h divides the segment ends finely).
  for (int k = 0; k < 300000; ++k) {
    const double t = k * h;
    const Eigen::Vector2d k1 = f(t, x), k2 = f(t + h / 2, x + h / 2 * k1),
                          k3 = f(t + h / 2, x + h / 2 * k2), k4 = f(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if ((k + 1) % 50000 == 0) {
      const Eigen::Vector2d exact = hook.bicycle_state((k + 1) * h);
      EXPECT_LT((x - exact).norm(), 1e-7 * exact.norm() + 1e-9) << (k + 1) * h;
    }
  }
}

TEST(Fishhook, LateralAccelerationIsClippedAtTheTyreLimit) {
  const Fishhook hook;
  double peak_linear = 0.0, peak_clipped = 0.0;
  for (double t = 0.0; t <= 8.0; t += 1e-3) {
    peak_linear = std::max(peak_linear, std::abs(hook.linear_lateral_acceleration(t)));
    peak_clipped = std::max(peak_clipped, std::abs(hook.lateral_acceleration(t)));
  }
  EXPECT_GT(peak_linear, 1.9 * kG);  // about 6.5 x 0.3 g: the linear model is not physical
  EXPECT_NEAR(peak_clipped, 0.8 * kG, 1e-12);
  // During the hold the linear response settles to -SS 0.3 g = -1.95 g.
  EXPECT_NEAR(hook.linear_lateral_acceleration(4.2), -6.5 * 0.3 * kG, 1e-3 * kG);
}

TEST(Fishhook, RollMomentIsSprungMassTimesArmTimesAcceleration) {
  const Fishhook hook;
  const auto p = VehicleParameters::defaults();
  const InputHistory h = hook.input_history(p, 1e-3);
  EXPECT_EQ(h.num_samples(), 8001);
  for (const Eigen::Index k : {0, 600, 700, 1200, 3000, 4600}) {
    EXPECT_NEAR(h.u(half_car::kMx, k), p.m_s * p.h_r * hook.lateral_acceleration(k * 1e-3), 1e-9);
  }
  EXPECT_TRUE(h.u.row(half_car::kZrL).isZero(0.0));
  EXPECT_GT(h.u(half_car::kMx, 600), 0.0);  // left turn first: body rolls right, theta > 0
}

TEST(Fishhook, RateIsTheAnalyticDerivativeAwayFromKinks) {
  const Fishhook hook;
  for (const double t : {0.55, 0.6, 1.0, 1.1, 4.45, 5.0}) {
    const double e = 1e-6;
    const double fd =
        (hook.lateral_acceleration(t + e) - hook.lateral_acceleration(t - e)) / (2.0 * e);
    EXPECT_NEAR(hook.lateral_acceleration_rate(t), fd, 1e-5 * (1.0 + std::abs(fd))) << t;
  }
}

TEST(Fishhook, InvalidOptionsNameTheOption) {
  FishhookOptions o;
  o.steering_ratio = -1.0;
  try {
    Fishhook hook(o);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(std::string(e.what()), "fishhook.steering_ratio = -1 is out of range (0, 100] (-)");
  }
  o = FishhookOptions();
  o.vehicle.speed = 0.0;
  EXPECT_THROW(Fishhook{o}, OptionError);
}

TEST(Fishhook, ASpeedTooSlowForTheLinearBicycleIsRejectedNamingTheSpeed) {
  FishhookOptions o;
  o.vehicle.speed = 1e-300;  // asked for ~1e300 degrees of steer and printed inf
  try {
    Fishhook hook(o);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.name(), "bicycle.speed");
    EXPECT_NE(std::string(e.what()).find("beyond the linear bicycle model's 30 deg"),
              std::string::npos)
        << e.what();
  }
  o.vehicle.speed = 10.0;
  EXPECT_NO_THROW(Fishhook{o});
}

TEST(Fishhook, AWindowThatEndsBeforeTheSteeringStartsIsRejected) {
  FishhookOptions o;
  o.start_time = 9.0;
  o.duration = 8.0;
  try {
    Fishhook hook(o);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(std::string(e.what()), "fishhook.duration = 8 is out of range (9, 1000] (s)");
  }
}

}  // namespace
}  // namespace hisnet::runtime
