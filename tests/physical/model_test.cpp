// The coupled model's invariants: static equilibrium, fluid volume, passivity, limit flags,
// and solver failures reported with time, state and CVODE's message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "physical/errors.h"
#include "physical/physical_cost.h"
#include "physical/simulation.h"
#include "tests/physical/test_support.h"

namespace hisnet::physical {
namespace {

const runtime::VehicleParameters kVehicle = runtime::VehicleParameters::defaults();

SolverOptions tight() {
  SolverOptions s = stage_solver_options();
  s.rtol = 1e-6;
  s.atol_factor = 1e-1;
  return s;
}

TEST(PhysicalHisModel, StaticEquilibriumIsAtRest) {
  const PhysicalParameters p;
  for (const BranchDesign& b : {testing::benchmark(p), testing::n17(p)}) {
    const PhysicalHisModel m(kVehicle, p, b);
    const auto y = m.initial_state();
    std::vector<double> dy(static_cast<std::size_t>(m.size()), 1.0);
    ASSERT_EQ(m.derivatives(y.data(), ExcitationSample{}, dy.data()), 0);
    for (int i = 0; i < m.size(); ++i)
      EXPECT_EQ(dy[static_cast<std::size_t>(i)], 0.0)
          << m.state_names()[static_cast<std::size_t>(i)];
    EXPECT_EQ(m.energy(y.data(), ExcitationSample{}), 0.0);
  }
}

TEST(PhysicalHisModel, StateLayoutNamesEveryPartState) {
  const PhysicalParameters p;
  const PhysicalHisModel m(kVehicle, p, testing::n17(p));
  // 8 mechanical + 2 x (2 chambers, 2 legs, node, accumulator, 1 junction, pipe Q, device x, u).
  EXPECT_EQ(m.size(), 8 + 2 * 10);
  const auto& n = m.state_names();
  EXPECT_NE(std::find(n.begin(), n.end(), "A.C.x"), n.end());
  EXPECT_NE(std::find(n.begin(), n.end(), "B.I.Q"), n.end());
  EXPECT_NE(std::find(n.begin(), n.end(), "A.dp_J1"), n.end());
}

// Fluid volume of each pipeline (chambers + node + junctions + accumulator liquid) is constant
// to solver tolerance, through a bump that drives large flows through every part.
TEST(PhysicalHisModel, FluidVolumeOfEachPipelineIsConserved) {
  const PhysicalParameters p;
  const PhysicalHisModel m(kVehicle, p, testing::n17(p));
  const auto y0 = m.initial_state();
  const double w0[2] = {m.fluid_volume(0, y0.data()), m.fluid_volume(1, y0.data())};
  double drift = 0.0, moved = 0.0;
  RunOptions ro;
  ro.solver = stage_solver_options();
  ro.trace = false;
  const int xl =
      static_cast<int>(std::find(m.state_names().begin(), m.state_names().end(), "A.dV_L") -
                       m.state_names().begin());
  ro.observe = [&](double, const double* y, const ExcitationSample&) {
    for (int x = 0; x < 2; ++x) drift = std::max(drift, std::abs(m.fluid_volume(x, y) - w0[x]));
    moved = std::max(moved, std::abs(y[xl]));
  };
  simulate(m, BumpExcitation(), ro, "volume test");
  ASSERT_GT(moved, 1e-5);  // the accumulator really took in fluid
  // "To solver tolerance": below rtol times the volume moved (a wrong flow term would give a
  // drift of the order of the volume moved itself).
  EXPECT_LT(drift, ro.solver.rtol * moved) << "drift " << drift << " m^3 of " << moved;
}

// Passivity: once the bump has passed, total mechanical + hydraulic + gas energy never rises.
TEST(PhysicalHisModel, StoredEnergyNeverIncreasesAfterTheInputStops) {
  const PhysicalParameters p;
  runtime::BumpOptions bo;
  bo.height = 0.02;
  bo.duration = 1.5;
  const BumpExcitation bump(bo);
  for (const BranchDesign& b : {testing::benchmark(p), testing::n17(p)}) {
    const PhysicalHisModel m(kVehicle, p, b);
    RunOptions ro;
    ro.solver = tight();
    ro.trace = false;
    double last = -1.0, peak = 0.0, worst_rise = 0.0;
    ro.observe = [&](double t, const double* y, const ExcitationSample& in) {
      const double e = m.energy(y, in);
      peak = std::max(peak, e);
      if (t > bump.end_time() + 1e-9) {
        if (last >= 0.0) worst_rise = std::max(worst_rise, e - last);
        if (std::getenv("HISNET_PRINT_ENERGY")) std::printf("%g %.12g\n", t, e);
        last = e;
      }
    };
    simulate(m, bump, ro, "energy test");
    ASSERT_GT(peak, 1.0);
    EXPECT_GT(last, 0.0);
    EXPECT_LT(last, 0.5 * peak);  // it did dissipate
    EXPECT_LE(worst_rise, 1e-7 * peak)
        << b.network.to_string() << ": rise " << worst_rise << " J of peak " << peak << " J";
  }
}

TEST(PhysicalHisModel, DeviceLeavingItsTravelIsFlagged) {
  const PhysicalParameters p;
  BranchDesign b = testing::n17(p);
  b.parts["C"].device.travel_limit = 1e-3;  // far too short for a 5 cm bump
  const PhysicalHisModel m(kVehicle, p, b);
  RunOptions ro;
  ro.solver = stage_solver_options();
  ro.trace = false;
  const RunResult r = simulate(m, BumpExcitation(), ro, "travel test");
  EXPECT_GT(r.limits.max_device_travel_ratio, 1.0);
  EXPECT_GT(r.limits.violation(m), 0.0);
  const auto flags = r.limits.flags(m, "bump");
  ASSERT_FALSE(flags.empty());
  EXPECT_NE(flags[0].find("dual-spring device 'C' left its travel limit"), std::string::npos)
      << flags[0];
  // The cost evaluator ends such a run early and reports it infeasible.
  const PhysicalCostResult c = PhysicalCostEvaluator(kVehicle).evaluate(p, b, "travel test");
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_TRUE(c.stopped_at_limit);
  EXPECT_GT(c.violation, 0.0);
}

// A unilateral tyre: over a bump high enough to throw the wheel, the tyre force never pulls
// (F_t >= -static load), the lift-off is flagged, and it makes the design infeasible unless
// the policy allows it.
TEST(PhysicalHisModel, ATyreThatLeavesTheRoadDoesNotPull) {
  const PhysicalParameters p;
  const BranchDesign b = testing::benchmark(p);
  const PhysicalHisModel m(kVehicle, p, b);
  runtime::BumpOptions bo;
  bo.height = 0.08;
  RunOptions ro;
  ro.solver = stage_solver_options();
  const RunResult r = simulate(m, BumpExcitation(bo), ro, "lift-off test");
  ASSERT_GE(r.limits.lift_off_at, 0.0);
  EXPECT_LT(r.limits.min_tyre_load, 0.0);  // the spring-damper law alone would pull
  const Eigen::VectorXd ft = r.column(kOutFtR);
  EXPECT_GE(ft.minCoeff(), -m.loads().tyre_load_R - 1e-9);
  EXPECT_NEAR(ft.minCoeff(), -m.loads().tyre_load_R, 1e-9);  // and it did reach zero contact
  EXPECT_LT(r.limits.cavitation_at, 0.0);                    // lift-off alone
  EXPECT_GT(r.limits.violation(m), 0.0);
  LimitPolicy allow;
  allow.allow_lift_off = true;
  EXPECT_LE(r.limits.violation(m, allow), 0.0);
  const auto flags = r.limits.flags(m, "bump");
  ASSERT_FALSE(flags.empty());
  EXPECT_NE(flags.back().find("a tyre lost contact"), std::string::npos) << flags.back();
}

// Cavitation: at a low system pressure the upper chambers are drawn towards vacuum; with
// entrained air the oil softens and the absolute pressure stays positive, the run is flagged
// and counted infeasible unless the policy allows it.
TEST(PhysicalHisModel, PressureNearVacuumIsCavitationNotANegativePressure) {
  PhysicalParameters p;
  p.system_pressure = 4e5;
  p.accumulator.precharge_pressure = 3e5;
  const BranchDesign b = testing::benchmark(p);
  const PhysicalHisModel m(kVehicle, p, b);
  runtime::BumpOptions bo;
  bo.height = 0.03;
  RunOptions ro;
  ro.solver = stage_solver_options();
  ro.trace = false;
  const RunResult r = simulate(m, BumpExcitation(bo), ro, "cavitation test");
  ASSERT_GE(r.limits.cavitation_at, 0.0) << "min pressure " << r.limits.min_pressure;
  EXPECT_GT(r.limits.min_pressure, 0.0);
  EXPECT_LT(r.limits.lift_off_at, 0.0);  // cavitation alone
  EXPECT_GT(r.limits.violation(m), 0.0);
  LimitPolicy allow;
  allow.allow_cavitation = true;
  EXPECT_LE(r.limits.violation(m, allow), 0.0);
  allow.allow_lift_off = true;
  // The cost evaluator counts it infeasible by default and feasible when allowed.
  PhysicalCostOptions co;
  co.bump = bo;
  EXPECT_GT(PhysicalCostEvaluator(kVehicle, co).evaluate(p, b, "cavitation").violation, 0.0);
  co.policy = allow;
  const PhysicalCostResult allowed = PhysicalCostEvaluator(kVehicle, co).evaluate(p, b, "allowed");
  ASSERT_TRUE(allowed.ok) << allowed.message;
  EXPECT_LE(allowed.violation, 0.0);
  EXPECT_FALSE(allowed.flags.empty());  // still flagged
}

TEST(PhysicalHisModel, SolverFailureReportsTimeStateAndCvodeMessage) {
  const PhysicalParameters p;
  const PhysicalHisModel m(kVehicle, p, testing::benchmark(p));
  RunOptions ro;
  ro.solver = stage_solver_options();
  ro.solver.max_steps = 3;  // CVODE's mxstep, far too few to cross the bump
  try {
    simulate(m, BumpExcitation(), ro, "starved solver, bump");
    FAIL() << "no SolverError";
  } catch (const SolverError& e) {
    const std::string w = e.what();
    EXPECT_EQ(e.flag_name(), "CV_TOO_MUCH_WORK");
    EXPECT_GT(e.time(), 0.0);
    EXPECT_NE(w.find("starved solver, bump: CVODE failed at t = "), std::string::npos) << w;
    EXPECT_NE(e.cvode_message().find("mxstep"), std::string::npos) << e.cvode_message();
    EXPECT_NE(w.find("z_uR="), std::string::npos) << w;
    EXPECT_EQ(e.state().size(), static_cast<std::size_t>(m.size()));
  }
}

TEST(PhysicalHisModel, AbsurdParametersExhaustTheStepBudgetWithAClearError) {
  PhysicalParameters p;
  p.fluid.bulk_modulus = 1e10;  // near-rigid oil in
  p.node_volume = 1e-8;         // a 10 mm^3 node and
  p.leg_pipe.length = 1e-3;     // 1 mm legs: microsecond dynamics
  p.orifice_min_transition_pressure = 0.0;
  p.valve_model = ValveModel::kOrifice;  // and orifice valves with no laminar floor
  const PhysicalHisModel m(kVehicle, p, testing::benchmark(p, 0.03));
  RunOptions ro;
  ro.solver = stage_solver_options();
  ro.solver.max_total_steps = 500;
  try {
    simulate(m, BumpExcitation(), ro, "absurd parameters, bump");
    FAIL() << "no SolverError";
  } catch (const SolverError& e) {
    EXPECT_GT(e.time(), 0.0);
    EXPECT_NE(e.cvode_message().find("solver.max_total_steps = 500"), std::string::npos)
        << e.cvode_message();
    EXPECT_NE(std::string(e.what()).find("CVODE failed at t = "), std::string::npos);
  }
}

}  // namespace
}  // namespace hisnet::physical
