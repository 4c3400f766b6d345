// The general path end to end (issue 13): runtime::NetworkModel::from_ports over the generated
// pipeline evaluators (codegen::port_model) and the port-operator state space
// (runtime/vehicle/half_car_port_model.h). At the accumulator inlet it must reproduce the branch
// path; at any other placement it must equal an independent Laplace-domain solve of the placed
// netlist coupled to the half-car (tests/support/laplace_half_car.h, no code shared with
// runtime/), both as a direct solve and through its state space C (sI - A)^-1 B + D + s D1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <complex>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "codegen/models/port_model.h"
#include "network/host_pipelines.h"
#include "runtime/models/network_model.h"
#include "runtime/models/port_network_model.h"
#include "runtime/numerics/state_space.h"
#include "runtime/optimization/design_evaluator.h"
#include "tests/support/laplace_half_car.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

namespace fs = std::filesystem;
using cd = std::complex<double>;
using runtime::NetworkModel;

Netlist shipped_host() {
  return Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net");
}

codegen::PortModelOptions fresh_cache(const std::string& name) {
  codegen::PortModelOptions o;
  o.jit.cache_dir =
      ::testing::TempDir() + "hisnet-port-path-" + name + "-" + std::to_string(::getpid());
  fs::remove_all(o.jit.cache_dir);
  return o;
}

NetworkModel as_model(runtime::PortNetworkModel m) {
  return NetworkModel::from_ports(std::make_shared<const runtime::PortNetworkModel>(std::move(m)));
}

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

// Values inside the design study's default ranges, a decade in from each end.
double random_value(const std::string& name, std::mt19937_64& rng) {
  if (name == "C_A") return log_uniform(rng, 1e-10, 1e-9);
  switch (name[0]) {
    case 'R':
      return log_uniform(rng, 1e6, 1e10);
    case 'I':
      return log_uniform(rng, 1e4, 1e9);
    default:
      return log_uniform(rng, 1e-12, 1e-8);
  }
}

cd random_s(std::mt19937_64& rng) {
  const double r = log_uniform(rng, 0.3, 1000.0);
  std::uniform_real_distribution<double> phase(0.05, M_PI - 0.05);
  return std::polar(r, phase(rng));
}

// Largest error of an output's row relative to that row's largest entry (an output's response
// to the three inputs has one scale; an entry far below it is cancellation, not signal).
double relative_error(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < b.rows(); ++i) {
    const double row = b.row(i).cwiseAbs().maxCoeff();
    if (row == 0.0) continue;
    worst = std::max(worst, (a.row(i) - b.row(i)).cwiseAbs().maxCoeff() / row);
  }
  return worst;
}

// The placed netlist with every parameter's value, as the independent solver's input.
testing::LaplaceNetlist laplace_netlist(const Netlist& net,
                                        const std::map<std::string, double>& value) {
  std::map<std::string, int> index{{"0", 0}};
  for (const auto& n : net.nodes()) {
    if (!index.count(n)) index.emplace(n, static_cast<int>(index.size()));
  }
  testing::LaplaceNetlist out;
  for (const auto& e : net.elements()) {
    const testing::LaplaceKind kind = e.kind == ElementKind::Resistance  ? testing::LaplaceKind::R
                                      : e.kind == ElementKind::Inertance ? testing::LaplaceKind::I
                                                                         : testing::LaplaceKind::C;
    out.elements.push_back({kind, index.at(e.node_a), index.at(e.node_b), value.at(e.parameter)});
  }
  for (const auto& pipeline : host_pipelines(net)) {
    const auto& ports = pipeline.netlist.ports();
    for (std::size_t k = 0; k < ports.size(); ++k) {
      out.ports.push_back({index.at(ports[k].node_pos),
                           static_cast<runtime::Chamber>(static_cast<int>(pipeline.chambers[k]))});
    }
  }
  return out;
}

TEST(PortPath, AtTheAccumulatorInletItEqualsTheBranchPathForEveryBuiltIn) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  const runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  const auto options = fresh_cache("inlet");
  for (const NetworkModel& branch : NetworkModel::builtin()) {
    SCOPED_TRACE(branch.id() + " " + branch.expr() + testing::seed_note(seed));
    const NetworkModel port = as_model(
        codegen::port_model(shipped_host(), {"R_Aa"}, parse_sp_network(branch.expr()), options));
    ASSERT_TRUE(port.is_port_model());
    ASSERT_EQ(port.parameters(), branch.parameters());
    std::map<std::string, double> values;
    for (const auto& p : branch.parameters()) values[p] = random_value(p, rng);
    const auto b = branch.bind(vehicle, values);
    const auto q = port.bind(vehicle, values);
    for (int k = 0; k < 10; ++k) {
      const cd s = random_s(rng);
      EXPECT_LT(relative_error(port.frequency_response(vehicle, q, s),
                               branch.frequency_response(vehicle, b, s)),
                1e-10)
          << "s = " << s;
    }
  }
}

// Minimal realisation at typical values: as many remainder states as the branch path. (At
// extreme corners of the value ranges a near-cancelling pole-zero pair of the common
// denominator can survive the realisation's rank cut: more states, the same response.)
TEST(PortPath, AtTheAccumulatorInletItHasTheBranchPathsStatesAtTypicalValues) {
  const auto vehicle = runtime::VehicleParameters::defaults();
  const auto options = fresh_cache("states");
  for (const NetworkModel& branch : NetworkModel::builtin()) {
    SCOPED_TRACE(branch.id() + " " + branch.expr());
    const NetworkModel port = as_model(
        codegen::port_model(shipped_host(), {"R_Aa"}, parse_sp_network(branch.expr()), options));
    std::map<std::string, double> values;
    for (const auto& p : branch.parameters()) {
      values[p] = p == "C_A" ? vehicle.C_A : p[0] == 'R' ? 1e8 : p[0] == 'I' ? 1e6 : 1e-10;
    }
    EXPECT_EQ(port.state_space(vehicle, port.bind(vehicle, values)).A.rows(),
              branch.state_space(vehicle, branch.bind(vehicle, values)).A.rows());
  }
}

TEST(PortPath, AtTheAccumulatorInletItGivesTheBranchPathsCost) {
  const runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  const optimization::DesignEvaluator evaluator(vehicle, runtime::CostOptions{});
  runtime::ChannelWorkspace workspace;
  for (const char* id : {"benchmark", "N4", "N15", "N17"}) {
    SCOPED_TRACE(id);
    const NetworkModel branch = NetworkModel::find_builtin(id);
    const NetworkModel port = as_model(codegen::port_model(
        shipped_host(), {"R_Aa"}, parse_sp_network(branch.expr()), fresh_cache("cost")));
    const auto values = branch.default_values(vehicle);
    std::map<std::string, double> set;
    for (const auto& p : branch.parameters()) {
      set[p] = values.count(p) ? values.at(p) : (p[0] == 'R' ? 1e8 : p[0] == 'I' ? 1e6 : 1e-10);
    }
    const auto a =
        evaluator.evaluate(branch.state_space(vehicle, branch.bind(vehicle, set)), workspace);
    const auto c =
        evaluator.evaluate(port.state_space(vehicle, port.bind(vehicle, set)), workspace);
    ASSERT_TRUE(a.ok && c.ok) << a.message << c.message;
    EXPECT_NEAR(c.J, a.J, 1e-9 * a.J);
    EXPECT_NEAR(c.roll_max, a.roll_max, 1e-9 * std::abs(a.roll_max));
  }
}

struct Placement {
  std::vector<std::string> sites;
  const char* candidate;
  bool mirror = true;
  bool one_set = true;
};

TEST(PortPath, AnyPlacementEqualsAnIndependentLaplaceSolveOfTheCoupledNetlist) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  const runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  const std::vector<Placement> placements{
      {{"R_Au"}, "I"},
      {{"R_Al"}, "C"},
      {{"R_Au"}, "R + I"},
      {{"R_Au", "R_Al"}, "C | (R + I)"},
      {{"R_Au", "R_Al"}, "I | C", true, false},
      {{"R_Au", "R_Aa"}, "R + C"},
      {{"R_Al"}, "R + C", false},
      {{"R_Au", "R_Bl"}, "I + (R | C)", false},
  };
  const auto options = fresh_cache("any");
  for (const Placement& pl : placements) {
    std::string where;
    for (const auto& s : pl.sites) where += s + " ";
    SCOPED_TRACE(std::string(pl.candidate) + " at " + where + (pl.mirror ? "" : "(no mirror)") +
                 testing::seed_note(seed));
    codegen::PortModelOptions o = options;
    o.placement.mirror = pl.mirror;
    o.placement.one_set = pl.one_set;
    const SitePlacement placed =
        place_at_sites(shipped_host(), pl.sites, parse_sp_network(pl.candidate), o.placement);
    const runtime::PortNetworkModel ports = codegen::port_model(placed, pl.candidate, o);
    const NetworkModel model = as_model(ports);
    std::map<std::string, double> values;
    for (const auto& p : model.parameters()) values[p] = random_value(p, rng);
    const auto bound = model.bind(vehicle, values);
    // Every parameter's value, the host's (R_u, R_l, R_a from the vehicle) included.
    const auto full = ports.bind(vehicle, values);
    std::map<std::string, double> by_name;
    for (std::size_t i = 0; i < full.size(); ++i) by_name[ports.parameters()[i].name] = full[i];
    const testing::LaplaceNetlist net = laplace_netlist(placed.netlist, by_name);
    const runtime::StateSpace ss = model.state_space(vehicle, bound);
    for (int k = 0; k < 8; ++k) {
      const cd s = random_s(rng);
      const Eigen::MatrixXcd reference = testing::laplace_half_car_response(vehicle, net, s);
      EXPECT_LT(relative_error(model.frequency_response(vehicle, bound, s), reference), 1e-9)
          << "direct solve, s = " << s;
      // The realisation (frequency scaling, Arnoldi) costs about a digit at the value corners.
      EXPECT_LT(relative_error(runtime::frequency_response(ss, s), reference), 1e-8)
          << "state space, s = " << s;
    }
  }
}

TEST(PortPath, AUserHostAsItIsEqualsTheIndependentSolve) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  const runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  const Netlist host = Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_cross_valve.net");
  const runtime::PortNetworkModel ports = codegen::port_model(host, fresh_cache("user-host"));
  const NetworkModel model = as_model(ports);
  const auto bound = model.bind(vehicle, {});
  const auto full = ports.bind(vehicle, {});
  std::map<std::string, double> by_name;
  for (std::size_t i = 0; i < full.size(); ++i) by_name[ports.parameters()[i].name] = full[i];
  const testing::LaplaceNetlist net = laplace_netlist(host, by_name);
  const runtime::StateSpace ss = model.state_space(vehicle, bound);
  for (int k = 0; k < 8; ++k) {
    const cd s = random_s(rng);
    SCOPED_TRACE(testing::seed_note(seed));
    const Eigen::MatrixXcd reference = testing::laplace_half_car_response(vehicle, net, s);
    EXPECT_LT(relative_error(runtime::frequency_response(ss, s), reference), 1e-9);
  }
}

TEST(PortPath, APortModelHasNoBranchOperatorOrClosedFormAndSaysSo) {
  const NetworkModel model = as_model(codegen::port_model(
      shipped_host(), {"R_Au"}, parse_sp_network("R + I"), fresh_cache("no-branch")));
  const runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  const auto bound = model.bind(vehicle, {{"R", 1e8}, {"I", 1e6}});
  EXPECT_FALSE(model.has_branch_jacobian());
  try {
    (void)model.transfer_matrix(vehicle, bound);
    FAIL() << "a port model gave a closed-form transfer matrix";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("port model"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)model.branch(bound), Error);
}

}  // namespace
}  // namespace hisnet
