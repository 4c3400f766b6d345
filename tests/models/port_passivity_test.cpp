// Reciprocity and passivity of the generated pipeline impedances on seeded random hosts
// (issue 13): for random R/I/C pipelines with positive values, Z(jw) = Z(jw)^T (GiNaC's nodal
// analysis with every entry computed, no symmetry assumed) and Re Z(jw) >= 0 (the eigenvalues
// of the Hermitian part of the generated Z = H / s) on a frequency grid.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <sstream>

#include "tests/models/port_test_support.h"

namespace hisnet {
namespace {

using testing::cd;

// A random pipeline between chamber nodes `ports` (names of its ports in `port_names`): 1-3
// internal nodes, a random tree over all nodes plus 1-3 extra elements, every element of a
// random kind; a node with one element gets a second one to the reference (so that the netlist
// is valid), and one element to the reference at least (so that the impedance exists).
void add_random_pipeline(std::ostringstream& net, const std::string& tag,
                         const std::vector<std::string>& port_names, std::mt19937_64& rng,
                         int& counter) {
  std::uniform_int_distribution<int> internal(1, 3), extra(1, 3), kind(0, 2);
  std::vector<std::string> nodes;
  for (std::size_t i = 0; i < port_names.size(); ++i)
    nodes.push_back(tag + "c" + std::to_string(i));
  const int n_internal = internal(rng);
  for (int i = 0; i < n_internal; ++i) nodes.push_back(tag + "n" + std::to_string(i));
  std::map<std::string, int> degree;
  const auto element = [&](const std::string& a, const std::string& b) {
    const char letter = "RIC"[kind(rng)];
    net << letter << ++counter << ' ' << a << ' ' << b << ' '
        << testing::random_value(kind_of_element_name(std::string(1, letter)), rng) << '\n';
    ++degree[a];
    ++degree[b];
  };
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    element(nodes[std::uniform_int_distribution<std::size_t>(0, i - 1)(rng)], nodes[i]);
  }
  const int n_extra = extra(rng);
  std::vector<std::string> all = nodes;
  all.push_back("0");
  for (int e = 0; e < n_extra; ++e) {
    std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
    const std::string a = all[pick(rng)], b = all[pick(rng)];
    if (a != b) element(a, b);
  }
  for (std::size_t i = port_names.size(); i < nodes.size(); ++i) {
    if (degree[nodes[i]] < 2) element(nodes[i], "0");
  }
  if (degree["0"] == 0) element(nodes.back(), "0");
  for (std::size_t i = 0; i < port_names.size(); ++i) {
    net << "port " << port_names[i] << ' ' << nodes[i] << '\n';
  }
}

Netlist random_host(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::ostringstream net;
  int counter = 0;
  // Either two pipelines of two chambers, or one of three and one of one.
  if (seed % 2 == 0) {
    add_random_pipeline(net, "a", {"left_upper", "right_lower"}, rng, counter);
    add_random_pipeline(net, "b", {"left_lower", "right_upper"}, rng, counter);
  } else {
    add_random_pipeline(net, "a", {"left_upper", "right_lower", "left_lower"}, rng, counter);
    add_random_pipeline(net, "b", {"right_upper"}, rng, counter);
  }
  return Netlist::parse(net.str(), "random-" + std::to_string(seed) + ".net");
}

std::vector<double> frequency_grid() {  // 0.01 Hz .. 1 kHz, 6 per decade
  std::vector<double> out;
  for (int k = 0; k <= 30; ++k) out.push_back(2 * M_PI * std::pow(10.0, -2.0 + k / 6.0));
  return out;
}

TEST(PortPassivity, RandomPipelinesAreReciprocalAndPassive) {
  for (std::uint64_t seed = 2000; seed < 2010; ++seed) {
    const Netlist host = random_host(seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + ":\n" + host.to_text());
    const auto d = codegen::derive_port_model(host);
    const auto functions = codegen::port_functions(d);
    std::map<std::string, double> values;
    for (const auto& [name, v] : host.bound_values()) values[name] = v;
    for (std::size_t k = 0; k < d.pipelines.size(); ++k) {
      for (const double w : frequency_grid()) {
        const cd s(0, w);
        // Reciprocity of the closed form, every entry derived on its own.
        const Eigen::MatrixXcd full = testing::symbolic_h(d.pipelines[k].netlist, values, s) / s;
        EXPECT_LE(testing::relative_difference(full.transpose(), full), 1e-10) << "w = " << w;
        // The generated Z (upper triangle evaluated, mirrored) equals it, and is passive.
        const Eigen::MatrixXcd z = testing::generated_h(d, functions, k, values, s) / s;
        EXPECT_LE(testing::relative_difference(z, full), 1e-9) << "w = " << w;
        const Eigen::MatrixXcd hermitian = (z + z.adjoint()) / 2.0;
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(hermitian);
        const double scale = z.cwiseAbs().maxCoeff();
        EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * scale) << "pipeline " << k << ", w = " << w;
      }
    }
  }
}

TEST(PortPassivity, AnActiveElementWouldBeCaught) {
  // The check above can fail: a negative resistance makes the Hermitian part indefinite.
  const Netlist host = Netlist::parse(
      "R1 a m 1e8\nR2 b m 1e8\nC1 m 0 1e-10\nR3 c n 1e8\nR4 d n 1e8\nC2 n 0 1e-10\n"
      "port left_upper a\nport right_lower b\nport left_lower c\nport right_upper d\n",
      "active.net");
  const auto d = codegen::derive_port_model(host);
  const auto functions = codegen::port_functions(d);
  std::map<std::string, double> values{{"R1", -1e8}, {"R2", 1e8},   {"R3", 1e8},
                                       {"R4", 1e8},  {"C1", 1e-10}, {"C2", 1e-10}};
  const Eigen::MatrixXcd z =
      testing::generated_h(d, functions, 0, values, cd(0, 10.0)) / cd(0, 10.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig((z + z.adjoint()) / 2.0);
  EXPECT_LT(eig.eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace hisnet
