// Small-amplitude consistency with runtime's linear network model (docs/MODEL.md §3, §4): as the
// bump height goes to 0 the nonlinear model's response converges to the linear model with the
// linearised parameters (orifice tangent resistance at zero flow, pipe laminar resistance and
// inertance, C = A_d^2/(k_1+k_2), C_A = V_g0/(n p_0)).
//
// The linear network has no leg inertance, so the legs are made 1 mm short here, and the
// orifices' laminar zone is widened (critical flow number 2e4) so that a 1 mm bump stays in it;
// with the default orifices the same convergence is shown at smaller bumps.
#include <gtest/gtest.h>

#include <cmath>

#include "physical/orifice_fit.h"
#include "physical/physical_cost.h"
#include "physical/realisation.h"
#include "physical/simulation.h"
#include "runtime/models/network_model.h"
#include "runtime/numerics/simulator.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/physical/test_support.h"

namespace hisnet::physical {
namespace {

const runtime::VehicleParameters kVehicle = runtime::VehicleParameters::defaults();
constexpr int kCompared = 9;  // z_s .. F_tR, the outputs both models share

PhysicalParameters short_legs(double critical_flow_number) {
  PhysicalParameters p;
  p.leg_pipe.length = 1e-3;
  p.critical_flow_number = critical_flow_number;
  p.orifice_min_transition_pressure = 0.0;
  p.valve_model = ValveModel::kOrifice;  // the orifice valves' tangent is what is compared
  p.upper_valve_diameter = 0.0103;       // the fitted sizes of the old default benchmark
  p.lower_valve_diameter = 0.0107;
  return p;
}

runtime::VehicleParameters linearised_vehicle(const PhysicalHisModel& m) {
  runtime::VehicleParameters v = kVehicle;
  v.R_u = m.upper_valve().tangent_resistance(0.0) + m.leg().laminar_resistance();
  v.R_l = m.lower_valve().tangent_resistance(0.0) + m.leg().laminar_resistance();
  v.C_A = m.accumulator().linear_compliance();
  return v;
}

// Largest relative difference of the peaks |y| of the shared outputs.
double worst_peak_difference(const RunResult& nonlinear, const runtime::SimulationResult& linear) {
  double worst = 0.0;
  for (int i = 0; i < kCompared; ++i) {
    const double lin = linear.outputs.col(i).cwiseAbs().maxCoeff();
    worst = std::max(worst, std::abs(nonlinear.peak_abs[static_cast<std::size_t>(i)] / lin - 1.0));
  }
  return worst;
}

RunResult run_small_bump(const PhysicalHisModel& m, double height) {
  runtime::BumpOptions bo;
  bo.height = height;
  RunOptions ro;
  ro.solver.rtol = 1e-6;
  ro.solver.atol_factor = 1e-2 * height / 0.05;  // tolerances scale with the amplitude
  ro.solver.max_order = 2;
  ro.trace = false;
  return simulate(m, BumpExcitation(bo), ro, "small bump");
}

runtime::SimulationResult linear_bump(const runtime::StateSpace& ss, double height) {
  runtime::BumpOptions bo;
  bo.height = height;
  return runtime::simulate(ss, runtime::Bump(bo).input_history());
}

TEST(LinearConsistency, BenchmarkMatchesTheLinearNetworkAtOneMillimetre) {
  const PhysicalParameters p = short_legs(2e4);
  const PhysicalHisModel m(kVehicle, p, testing::benchmark(p));
  runtime::VehicleParameters v = linearised_vehicle(m);
  v.R_a = m.branch_orifice("R_a").tangent_resistance(0.0);
  const auto ss =
      runtime::half_car_state_space(v, runtime::benchmark_branch(v), runtime::benchmark_branch(v));
  const double diff = worst_peak_difference(run_small_bump(m, 1e-3), linear_bump(ss, 1e-3));
  EXPECT_LT(diff, 0.02);
}

TEST(LinearConsistency, RealisedN17MatchesTheLinearNetworkAtOneMillimetre) {
  const PhysicalParameters p = short_legs(2e4);
  BranchDesign b = testing::n17(p);
  b.parts["C"].device.piston_mass = 0.01;  // the linear C has no piston inertance
  const PhysicalHisModel m(kVehicle, p, b);
  const runtime::VehicleParameters v = linearised_vehicle(m);
  PhysicalDesign d;
  d.branch = b;
  d.accumulator_volume = p.accumulator.volume;
  d.precharge_pressure = p.accumulator.precharge_pressure;
  const auto lin = linearised_values(d, p);
  // C | (R + I): the pipe's laminar friction is in series with the orifice.
  const std::map<std::string, double> values{{"R", lin.at("R") + lin.at("I.R_lam")},
                                             {"I", lin.at("I")},
                                             {"C", lin.at("C")},
                                             {"C_A", lin.at("C_A")}};
  const auto model = runtime::NetworkModel::find_builtin("N17");
  const auto ss = model.state_space(v, model.bind(v, values));
  const double diff = worst_peak_difference(run_small_bump(m, 1e-3), linear_bump(ss, 1e-3));
  EXPECT_LT(diff, 0.02);
}

TEST(LinearConsistency, DefaultOrificesConvergeToTheirTangentModelAsTheBumpShrinks) {
  const PhysicalParameters p = short_legs(1000.0);
  const PhysicalHisModel m(kVehicle, p, testing::benchmark(p));
  runtime::VehicleParameters v = linearised_vehicle(m);
  v.R_a = m.branch_orifice("R_a").tangent_resistance(0.0);
  const auto ss =
      runtime::half_car_state_space(v, runtime::benchmark_branch(v), runtime::benchmark_branch(v));
  double previous = 1e9;
  for (double h : {1e-3, 1e-4, 1e-5}) {
    const double diff = worst_peak_difference(run_small_bump(m, h), linear_bump(ss, h));
    EXPECT_LT(diff, previous) << "bump " << h << " m";
    previous = diff;
  }
  EXPECT_LT(previous, 0.02);
}

// The defaults describe one car in both models (docs/MODEL.md §5.1, §6.3; issue 15's target):
// at the default bump the physical benchmark's J is within 15 % of the network benchmark's,
// and it neither cavitates nor lifts a tyre in the bump or the fishhook.
TEST(LinearConsistency, TheDefaultPhysicalBenchmarkIsTheNetworkBenchmarksCarAtTheDefaultBump) {
  const PhysicalCostOptions co;
  const BenchmarkSizing sized = size_physical_benchmark(kVehicle, PhysicalParameters{}, co);
  const PhysicalCostResult physical =
      PhysicalCostEvaluator(kVehicle, co).evaluate(sized.params, sized.branch, "benchmark");
  ASSERT_TRUE(physical.ok) << physical.message;
  const auto ss = runtime::half_car_state_space(kVehicle, runtime::benchmark_branch(kVehicle),
                                                runtime::benchmark_branch(kVehicle));
  const runtime::SimulationResult linear = runtime::simulate(ss, runtime::Bump().input_history());
  const double J_linear = linear.outputs.col(runtime::half_car::kFR).cwiseAbs().maxCoeff();
  EXPECT_LT(std::abs(physical.J / J_linear - 1.0), 0.15)
      << "physical " << physical.J << " N, linear " << J_linear << " N";
  EXPECT_LE(physical.violation, 0.0);
  EXPECT_TRUE(physical.flags.empty()) << physical.flags.front();
  for (const LimitReport* l : {&physical.bump_limits, &physical.fishhook_limits}) {
    EXPECT_GT(l->min_pressure, sized.params.cavitation_pressure);
    EXPECT_GT(l->min_tyre_load, 0.0);
  }
}

}  // namespace
}  // namespace hisnet::physical
