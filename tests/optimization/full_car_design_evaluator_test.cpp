// The full car's design cost (docs/MODEL.md §5.8): each figure against a second computation
// (the general simulator at a tenth of the step for the peaks, the direct Laplace solve at s = 0
// for the warp stiffness), the mirror symmetry, the layouts' warp, and the refused options.
#include "runtime/optimization/full_car_design_evaluator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/errors.h"
#include "runtime/models/network_model.h"
#include "runtime/numerics/metrics.h"
#include "runtime/numerics/simulator.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/optimization/point_cost.h"

namespace hisnet::optimization {
namespace {

namespace fc = runtime::full_car;

// The peak of an output over a history from the general simulator (sampled extremes).
runtime::OutputMetrics simulated(const runtime::StateSpace& ss,
                                 const runtime::InputHistory& history) {
  const runtime::SimulationResult r = runtime::simulate(ss, history, {history.step, {}});
  EXPECT_TRUE(r.ok()) << r.message;
  return runtime::output_metrics(r);
}

TEST(FullCarDesignEvaluator, EachFigureIsTheLoadCaseItNamesSimulatedAtATenthOfTheStep) {
  const auto v = runtime::VehicleParameters::defaults();
  const runtime::CostOptions cost;  // 2 ms
  const FullCarDesignEvaluator e(v, cost, FullCarCostOptions{});
  const runtime::StateSpace ss = e.state_space(runtime::benchmark_branch(v));
  runtime::ChannelWorkspace ws;
  const FullCarDesignCost c = e.evaluate(ss, runtime::poles(ss), ws);
  ASSERT_TRUE(c.ok) << c.message;

  const double h = cost.step / 10;
  const runtime::FullCarParameters& p = e.car();
  const auto bump = simulated(ss, runtime::full_car_bump(cost.bump, fc::kFR, false, p, h));
  const auto roll = simulated(ss, runtime::full_car_fishhook(cost.fishhook, p, h));
  const auto pitch = simulated(ss, runtime::full_car_braking(runtime::BrakingOptions{}, p, h));
  // The evaluator's extremes are continuous-time ones (docs/MODEL.md §5.4): a finer sampled
  // run approaches them from below.
  EXPECT_NEAR(c.J, bump.peak_of("F_FR"), 2e-4 * c.J);
  EXPECT_GE(c.J * (1 + 1e-9), bump.peak_of("F_FR"));
  EXPECT_NEAR(c.peak_roll(), roll.peak_of("theta"), 2e-4 * c.peak_roll());
  EXPECT_NEAR(c.peak_pitch(), pitch.peak_of("phi"), 2e-4 * c.peak_pitch());
  EXPECT_LT(c.pitch_min, 0.0);  // braking pitches the nose down
  EXPECT_GT(c.J, 1000.0);

  // The warp stiffness against the direct Laplace-domain solve at s = 0.
  const Eigen::MatrixXcd H =
      runtime::full_car_port_frequency_response(p, e.pipelines(runtime::benchmark_branch(v)), 0.0);
  const double warp = (H(fc::kFtFL, fc::kZrFL) - H(fc::kFtFL, fc::kZrFR) - H(fc::kFtFL, fc::kZrRL) +
                       H(fc::kFtFL, fc::kZrRR))
                          .real();
  EXPECT_NEAR(c.warp, warp, 1e-9 * warp);
}

TEST(FullCarDesignEvaluator, ABumpUnderTheMirrorCornerCostsTheSame) {
  const auto v = runtime::VehicleParameters::defaults();
  FullCarCostOptions left, right;
  left.bump_corner = fc::kFL;
  right.bump_corner = fc::kFR;
  runtime::ChannelWorkspace ws;
  for (const FullCarLayout layout : {FullCarLayout::kCrossAxle, FullCarLayout::kPerAxle}) {
    left.layout = right.layout = layout;
    const FullCarDesignEvaluator l(v, {}, left), r(v, {}, right);
    const runtime::StateSpace ss = l.state_space(runtime::benchmark_branch(v));
    const FullCarDesignCost a = l.evaluate(ss, runtime::poles(ss), ws);
    const FullCarDesignCost b = r.evaluate(ss, runtime::poles(ss), ws);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_NEAR(a.J, b.J, 1e-9 * a.J) << to_string(layout);
  }
}

TEST(FullCarDesignEvaluator, TheCrossAxleLayoutIsSofterInWarpThanThePerAxleOne) {
  const auto v = runtime::VehicleParameters::defaults();
  FullCarCostOptions per;
  per.layout = FullCarLayout::kPerAxle;
  const FullCarDesignEvaluator cross(v, {}, {}), per_axle(v, {}, per);
  const double kc = static_warp_stiffness(cross.state_space(runtime::benchmark_branch(v)));
  const double kp = static_warp_stiffness(per_axle.state_space(runtime::benchmark_branch(v)));
  EXPECT_GT(kp, 2.0 * kc);  // 45.0 vs 20.5 kN/m (docs/MODEL.md §3.8)
  EXPECT_GT(kc, 2.0e4);
}

TEST(FullCarDesignEvaluator, EvaluatePointPutsTheModelsBranchInTheFullCar) {
  const auto v = runtime::VehicleParameters::defaults();
  const runtime::NetworkModel m = runtime::NetworkModel::find_builtin("R | C");
  const std::vector<double> bound = m.bind(v, {{"R", 3e8}, {"C", 4e-10}});
  const DesignEvaluator half(v, {}), full(v, {}, FullCarCostOptions{});
  runtime::ChannelWorkspace ws;
  const PointCost a = evaluate_point(m, v, half, bound, ws, 1e6);
  const PointCost b = evaluate_point(m, v, full, bound, ws, 1e6);
  ASSERT_TRUE(a.ok && b.ok) << a.message << b.message;
  EXPECT_FALSE(a.full_car);
  EXPECT_TRUE(b.full_car);
  const FullCarDesignCost direct = [&] {
    const runtime::StateSpace ss = full.full_car()->state_space(m.branch(bound));
    return full.full_car()->evaluate(ss, runtime::poles(ss), ws);
  }();
  EXPECT_EQ(b.J, direct.J);
  EXPECT_EQ(b.peak_pitch, direct.peak_pitch());
  EXPECT_EQ(b.warp, direct.warp);
  EXPECT_NE(a.J, b.J);  // the half car's F_R is another force

  // No exact gradient on the full car: a clear refusal, not a half-car gradient.
  runtime::SensitivityWorkspace sw;
  const PointCostGradient g = evaluate_point_with_gradient(m, v, full, bound, sw, 1e6);
  EXPECT_FALSE(g.cost.ok);
  EXPECT_NE(g.cost.message.find("full car"), std::string::npos);
}

TEST(FullCarDesignEvaluator, OptionsTheFullCarDoesNotHaveAreRefusedByName) {
  const auto v = runtime::VehicleParameters::defaults();
  const auto refused = [&](const runtime::CostOptions& cost, const FullCarCostOptions& o,
                           const std::string& name) {
    try {
      FullCarDesignEvaluator e(v, cost, o);
      ADD_FAILURE() << "accepted; expected a refusal naming " << name;
    } catch (const runtime::OptionError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  runtime::CostOptions peak_road;  // a random road has no peak
  peak_road.ride = runtime::RideCase::kRoughRoad;
  refused(peak_road, {}, "cost.norm");
  for (const auto output : {runtime::half_car::kFL, runtime::half_car::kTheta,
                            runtime::half_car::kDeltaL, runtime::half_car::kZs}) {
    runtime::CostOptions other;
    other.output = output;
    refused(other, {}, "cost.output");
  }
  FullCarCostOptions loose;
  loose.warp_limit = 0.5;
  refused({}, loose, "full_car.warp_limit");
  FullCarCostOptions hard;
  hard.braking.deceleration_g = 3.0;
  refused({}, hard, "braking.deceleration_g");
  EXPECT_THROW((void)full_car_layout_named("diagonal"), runtime::OptionError);
  EXPECT_THROW((void)full_car_corner_named("FX", "--bump-corner"), runtime::OptionError);
  EXPECT_EQ(full_car_corner_named("RL", "--bump-corner"), fc::kRL);
}

// The objective (docs/MODEL.md §5.8): an output at the bump's corner over the bump, or its
// stationary RMS on the four-wheel road, each against a second computation.
TEST(FullCarDesignEvaluator, TheObjectiveIsTheNamedOutputAtTheBumpsCornerOrItsRoadRms) {
  const auto v = runtime::VehicleParameters::defaults();
  FullCarCostOptions o;
  o.bump_corner = fc::kRL;
  runtime::CostOptions tyre;
  tyre.output = runtime::half_car::kFtR;  // the corner's tyre force
  const FullCarDesignEvaluator e(v, tyre, o);
  const runtime::StateSpace ss = e.state_space(runtime::benchmark_branch(v));
  runtime::ChannelWorkspace ws;
  const FullCarDesignCost c = e.evaluate(ss, runtime::poles(ss), ws);
  ASSERT_TRUE(c.ok) << c.message;
  const auto bump =
      simulated(ss, runtime::full_car_bump(tyre.bump, fc::kRL, false, e.car(), tyre.step / 10));
  EXPECT_NEAR(c.J, bump.peak_of("F_tRL"), 2e-4 * c.J);
  EXPECT_GT(std::abs(c.J - bump.peak_of("F_RL")), 0.05 * c.J);  // not the strut force

  for (const auto output : {runtime::half_car::kZddS, runtime::half_car::kFR,
                            runtime::half_car::kDeltaR, runtime::half_car::kFtR}) {
    runtime::CostOptions road;
    road.ride = runtime::RideCase::kRoughRoad;
    road.norm = runtime::CostNorm::kRms;
    road.output = output;
    const FullCarDesignEvaluator r(v, road, o);
    const FullCarDesignCost rc = r.evaluate(ss, runtime::poles(ss), ws);
    ASSERT_TRUE(rc.ok) << rc.message;
    const fc::Output y = full_car_objective_output(output, fc::kRL);
    EXPECT_EQ(rc.J, runtime::full_car_road_rms(ss, r.car(), road.road)(y)) << fc::kOutputNames[y];
    EXPECT_GT(rc.J, 0.0);
    EXPECT_EQ(rc.force_max, rc.J);
    // The constraints are the bump's study's: the road changes J only (to rounding: the road's
    // discretisation has one input column fewer).
    EXPECT_NEAR(rc.roll_max, c.roll_max, 1e-12 * std::abs(c.roll_max));
    EXPECT_NEAR(rc.pitch_min, c.pitch_min, 1e-12 * std::abs(c.pitch_min));
    EXPECT_NEAR(rc.warp, c.warp, 1e-12 * std::abs(c.warp));
  }
  EXPECT_EQ(full_car_objective_output(runtime::half_car::kFR, fc::kFL), fc::kFFL);
  EXPECT_EQ(full_car_objective_output(runtime::half_car::kDeltaR, fc::kRR), fc::kDeltaRR);
  EXPECT_EQ(full_car_objective_output(runtime::half_car::kZddS, fc::kRR), fc::kZddS);
}

}  // namespace
}  // namespace hisnet::optimization
