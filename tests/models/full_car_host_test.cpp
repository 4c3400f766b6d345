// Full-car hosts (issue 17, docs/MODEL.md §3.9): netlists whose ports are the eight corner
// chambers, compiled by the port path (codegen::port_model) and run on the 7-DOF full car.
// Without its pipe legs the shipped cross-axle host is the built-in cross-axle layout (and the
// per-axle host the per-axle layout) exactly; with them each pipeline's generated H = s Z equals
// an independent numeric nodal solve (tests/support/laplace_half_car.h, no code shared with
// runtime/ or symbolic/), and the full car's state space realises the legs' inertance exactly.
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
#include "enumeration/placement.h"
#include "network/host_pipelines.h"
#include "runtime/errors.h"
#include "runtime/models/network_model.h"
#include "runtime/models/port_network_model.h"
#include "runtime/numerics/state_space.h"
#include "runtime/optimization/full_car_design_evaluator.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "tests/support/laplace_half_car.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

namespace fs = std::filesystem;
using cd = std::complex<double>;
using runtime::NetworkModel;

Netlist spec_host(const std::string& name) {
  return Netlist::read_file(std::string(HISNET_SOURCE_DIR "/specs/hosts/") + name);
}

// The cross-axle host without its legs: each valve straight into the pipeline's node.
constexpr const char* kCrossAxleStar =
    "R_Afu fl_u nA R_u\nR_Aru rl_u nA R_u\nR_Afl fr_l nA R_l\nR_Arl rr_l nA R_l\n"
    "R_Aa nA nAc R_a\nC_A nAc 0 C_A\n"
    "R_Bfu fr_u nB R_u\nR_Bru rr_u nB R_u\nR_Bfl fl_l nB R_l\nR_Brl rl_l nB R_l\n"
    "R_Ba nB nBc R_a\nC_B nBc 0 C_A\n"
    "port front_left_upper fl_u\nport rear_left_upper rl_u\nport front_right_lower fr_l\n"
    "port rear_right_lower rr_l\nport front_left_lower fl_l\nport rear_left_lower rl_l\n"
    "port front_right_upper fr_u\nport rear_right_upper rr_u\n";

// The per-axle host without its legs, pipelines in per_axle_pipelines' order.
constexpr const char* kPerAxleStar =
    "R_Afu fl_u nAf R_u\nR_Afl fr_l nAf R_l\nR_Aaf nAf nAfc R_a\nC_Af nAfc 0 C_A\n"
    "R_Bfu fr_u nBf R_u\nR_Bfl fl_l nBf R_l\nR_Baf nBf nBfc R_a\nC_Bf nBfc 0 C_A\n"
    "R_Aru rl_u nAr R_u\nR_Arl rr_l nAr R_l\nR_Aar nAr nArc R_a\nC_Ar nArc 0 C_A\n"
    "R_Bru rr_u nBr R_u\nR_Brl rl_l nBr R_l\nR_Bar nBr nBrc R_a\nC_Br nBrc 0 C_A\n"
    "port front_left_upper fl_u\nport front_right_lower fr_l\nport front_left_lower fl_l\n"
    "port front_right_upper fr_u\nport rear_left_upper rl_u\nport rear_right_lower rr_l\n"
    "port rear_left_lower rl_l\nport rear_right_upper rr_u\n";

codegen::PortModelOptions fresh_cache(const std::string& name) {
  codegen::PortModelOptions o;
  o.jit.cache_dir =
      ::testing::TempDir() + "hisnet-full-car-host-" + name + "-" + std::to_string(::getpid());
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

// Candidate values inside the study's default ranges, a decade in from each end.
std::map<std::string, double> random_values(const NetworkModel& m, std::mt19937_64& rng) {
  std::map<std::string, double> out;
  for (const auto& p : m.parameters()) {
    out[p] = p == "C_A"    ? log_uniform(rng, 1e-10, 1e-9)
             : p[0] == 'R' ? log_uniform(rng, 1e6, 1e10)
             : p[0] == 'I' ? log_uniform(rng, 1e4, 1e9)
                           : log_uniform(rng, 1e-12, 1e-8);
  }
  return out;
}

cd random_s(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> phase(0.05, M_PI - 0.05);
  return std::polar(log_uniform(rng, 0.3, 1000.0), phase(rng));
}

// Largest error of an output's row relative to that row's largest entry.
double relative_error(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < b.rows(); ++i) {
    const double row = b.row(i).cwiseAbs().maxCoeff();
    if (row == 0.0) continue;
    worst = std::max(worst, (a.row(i) - b.row(i)).cwiseAbs().maxCoeff() / row);
  }
  return worst;
}

cd polynomial(const std::vector<double>& c, cd s) {
  cd out = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) out = out * s + *it;
  return out;
}

// H(s) of one full-car pipeline, k x k.
Eigen::MatrixXcd h_at(const runtime::FullCarPipeline& p, cd s) {
  const auto k = static_cast<Eigen::Index>(p.ports());
  Eigen::MatrixXcd h(k, k);
  const cd den = polynomial(p.den, s);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) {
      h(i, j) = polynomial(p.num[static_cast<std::size_t>(i * k + j)], s) / den;
    }
  }
  return h;
}

// The built-in layout's pipelines and the host's give the same full car at random s.
void expect_host_is_layout(const Netlist& host, bool cross_axle, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto v = runtime::VehicleParameters::defaults();
  const auto car = runtime::FullCarParameters::with_front_axle(v);
  const auto options = fresh_cache(cross_axle ? "cross" : "per");
  for (const char* id : {"benchmark", "N7", "N15", "N17"}) {
    const NetworkModel branch = NetworkModel::find_builtin(id);
    SCOPED_TRACE(std::string(id) + testing::seed_note(seed));
    const std::string site = cross_axle ? "R_Aa" : "R_Aaf";
    std::vector<std::string> sites{site};
    if (!cross_axle) sites.push_back("R_Aar");
    const NetworkModel port =
        as_model(codegen::port_model(host, sites, parse_sp_network(branch.expr()), options));
    ASSERT_TRUE(port.is_full_car_host_model());
    ASSERT_EQ(port.parameters(), branch.parameters());
    const auto values = random_values(branch, rng);
    const auto host_pipes = port.full_car_pipelines(v, port.bind(v, values));
    const auto G = branch.branch(branch.bind(v, values));
    const auto layout = cross_axle ? runtime::cross_axle_pipelines(v.R_u, v.R_l, G)
                                   : runtime::per_axle_pipelines(v.R_u, v.R_l, G);
    ASSERT_EQ(host_pipes.size(), layout.size());
    for (std::size_t k = 0; k < layout.size(); ++k) {
      EXPECT_EQ(host_pipes[k].chambers, layout[k].chambers) << "pipeline " << k;
    }
    for (int i = 0; i < 4; ++i) {
      const cd s = random_s(rng);
      EXPECT_LT(relative_error(runtime::full_car_port_frequency_response(car, host_pipes, s),
                               runtime::full_car_port_frequency_response(car, layout, s)),
                1e-9)
          << "s = " << s;
    }
  }
}

TEST(FullCarHost, WithoutItsLegsTheCrossAxleHostIsTheBuiltInLayout) {
  expect_host_is_layout(Netlist::parse(kCrossAxleStar, "cross_star.net"), true,
                        testing::test_seed());
}

TEST(FullCarHost, WithoutItsLegsThePerAxleHostIsTheBuiltInLayout) {
  expect_host_is_layout(Netlist::parse(kPerAxleStar, "per_star.net"), false,
                        testing::test_seed() + 1);
}

// The placed netlist with every parameter's value, one pipeline at a time, for the
// independent nodal solve (its chamber field is the half car's and unused here).
testing::LaplaceNetlist laplace_pipeline(const Netlist& pipeline,
                                         const std::map<std::string, double>& value) {
  std::map<std::string, int> index{{"0", 0}};
  for (const auto& n : pipeline.nodes()) {
    if (!index.count(n)) index.emplace(n, static_cast<int>(index.size()));
  }
  testing::LaplaceNetlist out;
  for (const auto& e : pipeline.elements()) {
    const testing::LaplaceKind kind = e.kind == ElementKind::Resistance  ? testing::LaplaceKind::R
                                      : e.kind == ElementKind::Inertance ? testing::LaplaceKind::I
                                                                         : testing::LaplaceKind::C;
    const double x = e.value ? *e.value : value.at(e.parameter);
    out.elements.push_back({kind, index.at(e.node_a), index.at(e.node_b), x});
  }
  for (const auto& p : pipeline.ports()) {
    out.ports.push_back({index.at(p.node_pos), runtime::Chamber::LeftUpper});
  }
  return out;
}

TEST(FullCarHost, TheShippedHostsPipelinesEqualAnIndependentNodalSolve) {
  const std::uint64_t seed = testing::test_seed() + 2;
  std::mt19937_64 rng(seed);
  const auto v = runtime::VehicleParameters::defaults();
  const auto options = fresh_cache("nodal");
  for (const char* file : {"his_cross_axle.net", "his_per_axle_full_car.net"}) {
    for (const char* candidate : {"R", "C | (R + I)"}) {
      SCOPED_TRACE(std::string(file) + ", " + candidate + testing::seed_note(seed));
      const Netlist host = spec_host(file);
      const std::string site = std::string(file) == "his_cross_axle.net" ? "R_Aa" : "R_Aaf";
      std::vector<std::string> sites{site};
      if (site == "R_Aaf") sites.push_back("R_Aar");
      const SitePlacement placed = place_at_sites(host, sites, parse_sp_network(candidate));
      const NetworkModel model = as_model(codegen::port_model(placed, candidate, options));
      auto values = random_values(model, rng);
      const auto pipes = model.full_car_pipelines(v, model.bind(v, values));
      for (const char* name : {"R_u", "R_l", "R_a"}) values[name] = v.get(name);
      if (!values.count("C_A")) values["C_A"] = v.C_A;
      const auto pipelines = host_pipelines(placed.netlist);
      ASSERT_EQ(pipes.size(), pipelines.size());
      for (std::size_t k = 0; k < pipes.size(); ++k) {
        const auto net = laplace_pipeline(pipelines[k].netlist, values);
        for (int i = 0; i < 3; ++i) {
          const cd s = random_s(rng);
          const Eigen::MatrixXcd expected = s * testing::laplace_port_impedance(net, s);
          EXPECT_LT(relative_error(h_at(pipes[k], s), expected), 1e-10)
              << "pipeline " << k << ", s = " << s;
        }
      }
    }
  }
}

// The legs' inertance enters the full car's mass matrix (the H's s^2 part): the state space
// C (sI - A)^-1 B + D + s D1 still equals the direct solve.
TEST(FullCarHost, TheFullCarsStateSpaceRealisesTheLegsExactly) {
  const std::uint64_t seed = testing::test_seed() + 3;
  std::mt19937_64 rng(seed);
  const auto v = runtime::VehicleParameters::defaults();
  const auto car = runtime::FullCarParameters::with_front_axle(v);
  const auto options = fresh_cache("realise");
  const NetworkModel model = as_model(codegen::port_model(
      spec_host("his_cross_axle.net"), {"R_Aa"}, parse_sp_network("C | (R + I)"), options));
  const auto pipes = model.full_car_pipelines(v, model.bind(v, random_values(model, rng)));
  const runtime::StateSpace ss = runtime::full_car_port_state_space(car, pipes);
  EXPECT_TRUE(runtime::is_stable(ss));
  for (int i = 0; i < 5; ++i) {
    const cd s = random_s(rng);
    EXPECT_LT(relative_error(runtime::frequency_response(ss, s),
                             runtime::full_car_port_frequency_response(car, pipes, s)),
              1e-9)
        << "s = " << s << testing::seed_note(seed);
  }
}

// The host is left-right symmetric (pipeline B mirrors A): a bump under FL and one under FR give
// the same peak strut force at their corners.
TEST(FullCarHost, TheShippedCrossAxleHostIsLeftRightSymmetric) {
  const auto v = runtime::VehicleParameters::defaults();
  const NetworkModel model =
      as_model(codegen::port_model(spec_host("his_cross_axle.net"), fresh_cache("mirror")));
  const auto bound = model.bind(v, {});
  double J[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    optimization::FullCarCostOptions o;
    o.bump_corner = side == 0 ? runtime::full_car::kFL : runtime::full_car::kFR;
    const optimization::FullCarDesignEvaluator e(v, {}, o);
    const runtime::StateSpace ss = e.state_space(model, v, bound);
    runtime::ChannelWorkspace w;
    const auto c = e.evaluate(ss, runtime::poles(ss), w);
    ASSERT_TRUE(c.ok) << c.message;
    J[side] = c.J;
  }
  EXPECT_NEAR(J[0], J[1], 1e-9 * J[1]);
  EXPECT_GT(J[1], 0.0);
}

TEST(FullCarHost, AFullCarHostHasNoHalfCarModelAndAHalfCarHostNoFullCarOne) {
  const auto v = runtime::VehicleParameters::defaults();
  const auto options = fresh_cache("refused");
  const NetworkModel full = as_model(codegen::port_model(spec_host("his_cross_axle.net"), options));
  const auto bound = full.bind(v, {});
  const auto message_of = [](const auto& f) -> std::string {
    try {
      f();
    } catch (const runtime::ModelError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message_of([&] { (void)full.state_space(v, bound); }).find("full-car host"),
            std::string::npos);
  EXPECT_NE(
      message_of([&] { (void)full.frequency_response(v, bound, cd(0, 1)); }).find("full-car host"),
      std::string::npos);
  EXPECT_NE(message_of([&] { (void)full.port_operators(v, bound); }).find("full-car host"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)full.port_model()->port_operators(
                  std::vector<double>(full.port_model()->parameters().size(), 1e8));
            }).find("full_car_pipelines"),
            std::string::npos);
  const NetworkModel half =
      as_model(codegen::port_model(spec_host("his_single_axle.net"), options));
  EXPECT_FALSE(half.is_full_car_host_model());
  EXPECT_NE(
      message_of([&] { (void)half.full_car_pipelines(v, half.bind(v, {})); }).find("half-car host"),
      std::string::npos);
  const NetworkModel branch = NetworkModel::find_builtin("N17");
  EXPECT_NE(
      message_of([&] {
        (void)branch.full_car_pipelines(v, branch.bind(v, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-9}}));
      }).find("branch model"),
      std::string::npos);
}

}  // namespace
}  // namespace hisnet
