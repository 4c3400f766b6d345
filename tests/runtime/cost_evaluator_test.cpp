#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/numerics/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/simulator.h"
#include "runtime/numerics/stationary_variance.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/runtime/test_networks.h"

namespace hisnet::runtime {
namespace {

using half_car::Output;

TEST(CostEvaluator, MatchesPeaksOfTheFullSimulations) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, g, g);
  const CostEvaluator evaluator(p);
  const CostResult r = evaluator.evaluate(ss);
  ASSERT_TRUE(r.ok()) << r.message;
  const CostOptions o;
  const SimulationOptions so{o.step, o.hold};
  const SimulationResult bump = simulate(ss, Bump().input_history(o.step), so);
  const SimulationResult hook = simulate(ss, Fishhook().input_history(p, o.step), so);
  // Both report the continuous-time peak (docs/MODEL.md §5.4), by separate code: the
  // allocation-free channel kernel and the dense simulation's extremes.
  const double J = output_metrics(bump).peak_of("F_R");
  const double roll = output_metrics(hook).peak_of("theta");
  EXPECT_NEAR(r.J, J, 1e-10 * J);
  EXPECT_NEAR(r.peak_roll, roll, 1e-10 * roll);
  // ... which is above the largest sample by the inter-sample curvature (here 3e-4).
  const double sampled = bump.outputs.col(Output::kFR).cwiseAbs().maxCoeff();
  EXPECT_GT(r.J, sampled * (1.0 + 1e-5));
}

TEST(CostEvaluator, AnotherObjectiveOutputIsThatOutputsPeakOverTheBump) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, g, g);
  const CostOptions o;
  const SimulationResult bump =
      simulate(ss, Bump().input_history(o.step), SimulationOptions{o.step, o.hold});
  for (const char* name : {"F_tR", "Delta_R", "zdd_s", "F_L"}) {
    CostOptions c;
    c.output = cost_output_named(name);
    const CostResult r = CostEvaluator(p, c).evaluate(ss);
    ASSERT_TRUE(r.ok()) << r.message;
    const double want = output_metrics(bump).peak_of(name);
    EXPECT_NEAR(r.J, want, 1e-10 * want) << name;
    EXPECT_EQ(c.to_json()["output"], name);  // in the config hash: another study
  }
  EXPECT_FALSE(CostOptions().to_json().contains("output"));  // F_R: the hashes stay
}

TEST(CostOptions, AnOutputThatIsNoBumpObjectiveIsRefusedWithTheAllowedNames) {
  try {
    (void)cost_output_named("theta");
    FAIL() << "no error";
  } catch (const OptionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cost.output"), std::string::npos) << what;
    EXPECT_NE(what.find("F_tR"), std::string::npos) << what;
  }
}

TEST(CostEvaluator, BenchmarkValuesArePhysicallySized) {
  const auto p = VehicleParameters::defaults();
  const CostResult r =
      CostEvaluator(p).evaluate(half_car_state_space(p, benchmark_branch(p), benchmark_branch(p)));
  ASSERT_TRUE(r.ok());
  // 5 cm bump: the strut force exceeds the spring-only value k_R h_b/2 but stays below
  // the tyre's k_tR h_b; the roll peak exceeds the static 0.8 g roll angle (overshoot).
  EXPECT_GT(r.J, 25000.0 * 0.05 / 2.0);
  EXPECT_LT(r.J, 200000.0 * 0.05);
  const double l = p.l_L, A = p.upper_area() + p.lower_area();
  const double k_susp = 2.0 * p.k_L * l * l + 2.0 * l * l * A * A / p.C_A;
  const double k_tyre = 2.0 * p.k_tL * l * l;
  const double static_roll = p.m_s * p.h_r * 0.8 * 9.80665 * (1.0 / k_susp + 1.0 / k_tyre);
  EXPECT_GT(r.peak_roll, static_roll);
  EXPECT_LT(r.peak_roll, 2.0 * static_roll);
}

TEST(CostOptions, StepBelowTheSampleCapIsARangeErrorNamingTheStep) {
  CostOptions o;
  o.step = 1e-9;  // would ask for billions of samples (std::bad_alloc)
  try {
    o.validate();
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.name(), "cost.step");
    EXPECT_NE(std::string(e.what()).find("is out of range"), std::string::npos) << e.what();
  }
  o.step = std::max(o.bump.duration, o.fishhook.duration) / kMaxSamples;
  EXPECT_NO_THROW(o.validate());
}

TEST(CostEvaluator, RmsNormIsSelectable) {
  const auto p = VehicleParameters::defaults();
  const StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  CostOptions o;
  o.norm = CostNorm::kRms;
  const CostResult r = CostEvaluator(p, o).evaluate(ss);
  const SimulationResult bump =
      simulate(ss, Bump().input_history(o.step), SimulationOptions{o.step, o.hold});
  const Eigen::VectorXd F = bump.outputs.col(Output::kFR);
  EXPECT_NEAR(r.J, std::sqrt(F.squaredNorm() / F.size()), 1e-12 * r.J);
}

TEST(CostEvaluator, OnTheRoughRoadJIsTheOutputsStationaryRmsAndTheRollIsUnchanged) {
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, g, g);
  CostOptions o;
  o.ride = RideCase::kRoughRoad;
  o.norm = CostNorm::kRms;
  o.output = half_car::kZddS;
  const CostResult road = CostEvaluator(p, o).evaluate(ss);
  ASSERT_TRUE(road.ok()) << road.message;
  const std::array<Eigen::Index, 2> tracks{half_car::kZrL, half_car::kZrR};
  const double want =
      std::sqrt(stationary_variance(ss, half_car::kZddS, tracks, track_filter(o.road)));
  EXPECT_DOUBLE_EQ(road.J, want);
  EXPECT_GT(road.J, 0.5);  // m/s^2 on a class C road at 20 m/s: about 1.1
  EXPECT_LT(road.J, 2.0);
  // The same fishhook run (its column discretised alone: equal to rounding).
  const double roll = CostEvaluator(p).evaluate(ss).peak_roll;
  EXPECT_NEAR(road.peak_roll, roll, 1e-12 * roll);
  // A rougher road scales the variance by its class PSD: class D is 4x C, RMS 2x.
  o.road.road_class = RoadClass::kD;
  EXPECT_NEAR(CostEvaluator(p, o).evaluate(ss).J, 2 * want, 1e-12 * want);
}

TEST(CostOptions, ThePeakNormOnTheRoughRoadIsRefusedNamingTheNorm) {
  CostOptions o;
  o.ride = RideCase::kRoughRoad;
  try {
    o.validate();
    FAIL() << "a random road has no peak";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("cost.norm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use rms"), std::string::npos) << e.what();
  }
  o.norm = CostNorm::kRms;
  o.output = half_car::kZs;  // the road's long waves, not the suspension (docs/MODEL.md §5.6)
  try {
    o.validate();
    FAIL() << "z_s on the road is refused";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("cost.output"), std::string::npos) << e.what();
  }
  o.output = half_car::kZddS;
  o.road.speed = -1;
  EXPECT_THROW(o.validate(), OptionError);
}

// A model whose damping is within the Lyapunov solver's rounding though is_stable passes it
// (poles -2e-9 +- 300i beside -1e6): the point is not evaluable, with a message; nothing throws.
TEST(CostEvaluator, ARoadModelTheLyapunovSolveCannotResolveIsAPointThatFailsNotAThrow) {
  const StateSpace ss = testing::nearly_lossless_half_car();
  ASSERT_TRUE(is_stable(ss));
  CostOptions o;
  o.ride = RideCase::kRoughRoad;
  o.norm = CostNorm::kRms;
  o.output = half_car::kZddS;
  const CostResult r = CostEvaluator(VehicleParameters::defaults(), o).evaluate(ss);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("rough road"), std::string::npos) << r.message;
  EXPECT_TRUE(std::isinf(r.J));
}

TEST(CostEvaluator, LeftWheelBumpMeasuresTheInterconnectionForce) {
  const auto p = VehicleParameters::defaults();
  const StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  CostOptions o;
  o.bump.wheel = Wheel::kLeft;
  const double left = CostEvaluator(p, o).evaluate(ss).J;
  const double right = CostEvaluator(p).evaluate(ss).J;
  EXPECT_GT(left, 0.0);
  EXPECT_LT(left, right);
}

TEST(CostEvaluator, UnstableModelGivesStatusAndInfinityNotNan) {
  const auto p = VehicleParameters::defaults();
  StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  ss.A(5, 1) = 500.0;
  const CostResult r = CostEvaluator(p).evaluate(ss);
  EXPECT_EQ(r.status, CostStatus::kUnstable);
  EXPECT_TRUE(std::isinf(r.J));
  EXPECT_TRUE(std::isinf(r.peak_roll));
  EXPECT_NE(r.message.find("pole"), std::string::npos);
}

TEST(CostEvaluator, RepeatedEvaluationsWithOneWorkspaceAreIdentical) {
  const auto p = VehicleParameters::defaults();
  const CostEvaluator evaluator(p);
  const StateSpace a =
      half_car_state_space(p, testing::n17_branch(p.C_A), testing::n17_branch(p.C_A));
  const StateSpace b = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  CostWorkspace ws;
  const CostResult first = evaluator.evaluate(a, ws);
  evaluator.evaluate(b, ws);
  const CostResult again = evaluator.evaluate(a, ws);
  EXPECT_EQ(first.J, again.J);
  EXPECT_EQ(first.peak_roll, again.peak_roll);
}

}  // namespace
}  // namespace hisnet::runtime
