// The half-car driven by pipeline port operators (runtime/vehicle/half_car_port_model.h):
// equivalence with the branch path, its own frequency response, minimality and the errors.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <string>

#include "runtime/errors.h"
#include "runtime/models/network_model.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/vehicle/half_car_frequency_response.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/half_car_port_model.h"
#include "runtime/vehicle/port_split.h"
#include "tests/runtime/port_model_test_support.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

using testing::random_test_point;
using testing::scaled_difference;
using testing::seed_note;

std::vector<PortOperator> branch_form(const VehicleParameters& p, const BranchOperator& G) {
  return {port_operator_from_branch(p, G, 'A'), port_operator_from_branch(p, G, 'B')};
}

// Bound values of a built-in: its defaults (C_A, the benchmark's R = R_a), other elements
// log-uniform around typical optima (R ~ 3e8, I ~ 2e7, C ~ 5e-10).
std::vector<double> typical_values(const NetworkModel& m, const VehicleParameters& p,
                                   std::mt19937_64& rng) {
  std::uniform_real_distribution<double> spread(-0.7, 0.7);
  std::map<std::string, double> values = m.default_values(p);
  for (const std::string& name : m.parameters()) {
    if (values.count(name) != 0) continue;
    const double base = name[0] == 'R' ? 3e8 : name[0] == 'I' ? 2e7 : 5e-10;
    values[name] = base * std::exp(spread(rng));
  }
  return m.bind(p, values);
}

TEST(HalfCarPortModel, BranchFormReproducesTheBranchPathForEveryBuiltInCandidate) {
  const VehicleParameters p = VehicleParameters::defaults();
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  const std::vector<NetworkModel> models = NetworkModel::builtin();
  ASSERT_EQ(models.size(), 18u);  // the benchmark and N1..N17
  for (const NetworkModel& m : models) {
    const BranchOperator G = m.branch(typical_values(m, p, rng));
    const StateSpace branch = half_car_state_space(p, G, G);
    const StateSpace port = half_car_port_state_space(p, branch_form(p, G));
    EXPECT_EQ(port.num_states(), branch.num_states()) << m.id() << seed_note(seed);
    EXPECT_EQ(port.state_names, branch.state_names) << m.id();
    EXPECT_EQ(port.output_names, branch.output_names) << m.id();
    for (int point = 0; point < 10; ++point) {
      const std::complex<double> s = random_test_point(rng);
      const Eigen::MatrixXcd H = frequency_response(port, s);
      EXPECT_LE(scaled_difference(H, frequency_response(branch, s)), 1e-10)
          << m.id() << " at s = " << s << seed_note(seed);
      // And the direct solve of the branch form (runtime/vehicle/half_car_frequency_response.h).
      EXPECT_LE(scaled_difference(H, half_car_frequency_response(p, G, G, s)), 1e-10)
          << m.id() << " at s = " << s << seed_note(seed);
    }
  }
}

TEST(HalfCarPortModel, DifferentBranchesPerPipelineReproduceTheBranchPath) {
  const VehicleParameters p = VehicleParameters::defaults();
  const BranchOperator GA = branch_from_network_impedance({1e8, 1e6}, {1.0, 1e-3, 1e-5}, p.C_A);
  const BranchOperator GB = benchmark_branch(p);
  const StateSpace branch = half_car_state_space(p, GA, GB);
  const StateSpace port = half_car_port_state_space(
      p, {port_operator_from_branch(p, GA, 'A'), port_operator_from_branch(p, GB, 'B')});
  EXPECT_EQ(port.num_states(), 10);
  EXPECT_EQ(port.state_names, branch.state_names);
  std::mt19937_64 rng(testing::test_seed());
  for (int point = 0; point < 10; ++point) {
    const std::complex<double> s = random_test_point(rng);
    EXPECT_LE(scaled_difference(frequency_response(port, s), frequency_response(branch, s)), 1e-10);
  }
}

TEST(HalfCarPortModel, N17BranchFormHasTwoStatesPerPipeline) {
  const VehicleParameters p = VehicleParameters::defaults();
  const BranchOperator n17 = NetworkModel::find_builtin("N17").branch(
      NetworkModel::find_builtin("N17").bind(p, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-11}}));
  const StateSpace ss = half_car_port_state_space(p, branch_form(p, n17));
  EXPECT_EQ(ss.num_states(), 8 + 2 + 2);
  EXPECT_EQ(ss.state_names[8], "eta_A1");
  EXPECT_EQ(ss.state_names[11], "eta_B2");
  EXPECT_TRUE(is_stable(ss));
}

// The design cost (bump J, fishhook peak roll) of the branch form equals the branch path's: what
// the optimiser sees does not depend on the path.
TEST(HalfCarPortModel, BranchFormGivesTheBranchPathsDesignCost) {
  const VehicleParameters p = VehicleParameters::defaults();
  const CostEvaluator evaluator(p);
  for (const BranchOperator& G :
       {benchmark_branch(p),
        branch_from_network_impedance({6.17e8, 9.46e7}, {1.0, 6.17e8 * 4.98e-10, 9.46e7 * 4.98e-10},
                                      1.46e-9)}) {
    const CostResult branch = evaluator.evaluate(half_car_state_space(p, G, G));
    const CostResult port = evaluator.evaluate(half_car_port_state_space(p, branch_form(p, G)));
    ASSERT_TRUE(branch.ok() && port.ok()) << branch.message << port.message;
    EXPECT_NEAR(port.J, branch.J, 1e-9 * branch.J);
    EXPECT_NEAR(port.peak_roll, branch.peak_roll, 1e-9 * branch.peak_roll);
  }
}

// A two-site placement (I + R at both valves of pipeline A, C | (R + I) at its inlet): the
// state space against the direct solve of the same equations with H(s) plugged in.
TEST(HalfCarPortModel, StateSpaceReproducesTheDirectLaplaceSolveWithHPluggedIn) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double I = 3e6, R = 1e8, Ii = 1e6, C = 1e-11;
  const BranchOperator G =
      branch_from_network_impedance({R, Ii}, {1.0, R * C, Ii * C}, p.C_A);  // C | (R + I)
  PortOperator A = port_operator_from_branch(p, G, 'A');
  for (const int d : {0, 3}) {  // + I s^2 Q on both diagonal entries (inertance at the valve)
    auto& e = A.num[static_cast<std::size_t>(d)];
    e.resize(std::max(e.size(), G.Q.size() + 2), 0.0);
    for (std::size_t m = 0; m < G.Q.size(); ++m) e[m + 2] += I * G.Q[m];
  }
  const std::vector<PortOperator> pipelines{A, port_operator_from_branch(p, G, 'B')};
  StateSpace ss;
  half_car_port_state_space(p, pipelines, ss);
  EXPECT_EQ(ss.num_states(), 12);
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  for (int point = 0; point < 12; ++point) {
    const std::complex<double> s = random_test_point(rng);
    const Eigen::MatrixXcd direct = half_car_port_frequency_response(p, pipelines, s);
    EXPECT_LE(scaled_difference(frequency_response(ss, s), direct), 1e-10)
        << "s = " << s << seed_note(seed);
  }
  // Reusing the output object gives the same state space.
  const StateSpace fresh = half_car_port_state_space(p, pipelines);
  half_car_port_state_space(p, pipelines, ss);
  EXPECT_EQ(ss.A, fresh.A);
  EXPECT_EQ(ss.C, fresh.C);
  EXPECT_EQ(ss.D1, fresh.D1);
}

std::string message_of(const VehicleParameters& p, const std::vector<PortOperator>& pipelines) {
  try {
    half_car_port_state_space(p, pipelines);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(HalfCarPortModel, RejectsAChamberThatIsThePortOfNoPipeline) {
  const VehicleParameters p = VehicleParameters::defaults();
  const std::string m = message_of(p, {port_operator_from_branch(p, benchmark_branch(p), 'A')});
  EXPECT_NE(m.find("chamber LeftLower is the port of no pipeline"), std::string::npos) << m;
}

TEST(HalfCarPortModel, RejectsAChamberThatIsThePortOfTwoPipelines) {
  const VehicleParameters p = VehicleParameters::defaults();
  std::vector<PortOperator> pipelines = branch_form(p, benchmark_branch(p));
  pipelines[1].chambers[0] = Chamber::LeftUpper;
  const std::string m = message_of(p, pipelines);
  EXPECT_NE(m.find("chamber LeftUpper is a port in both pipeline A and pipeline B"),
            std::string::npos)
      << m;
}

TEST(HalfCarPortModel, ReportsAnInvalidPipelineByItsLabel) {
  const VehicleParameters p = VehicleParameters::defaults();
  std::vector<PortOperator> pipelines = branch_form(p, benchmark_branch(p));
  pipelines[1].num[1] = {1.0, 2.0, 3.0};
  const std::string m = message_of(p, pipelines);
  EXPECT_NE(m.find("pipeline B: H[0][1] and H[1][0] differ"), std::string::npos) << m;
}

TEST(HalfCarPortModel, RejectsAMassMatrixThatIsNotPositiveDefinite) {
  const VehicleParameters p = VehicleParameters::defaults();
  std::vector<PortOperator> pipelines = branch_form(p, benchmark_branch(p));
  // A negative inertance on the LeftUpper port, large enough to outweigh the masses.
  pipelines[0].num[0].resize(3, 0.0);
  pipelines[0].num[0][2] = -1e12;
  const std::string m = message_of(p, pipelines);
  EXPECT_NE(m.find("make the mass matrix not positive definite"), std::string::npos) << m;
  // A small negative inertance is still a valid model.
  pipelines[0].num[0][2] = -1e3;
  EXPECT_EQ(message_of(p, pipelines), "");
}

}  // namespace
}  // namespace hisnet::runtime
