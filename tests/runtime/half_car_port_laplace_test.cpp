// The port-operator half-car against the independent Laplace-domain solve of the full netlist
// (tests/support/laplace_half_car.h), for placements whose port operator is derived by hand.

#include <gtest/gtest.h>

#include <complex>
#include <random>

#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/half_car_port_model.h"
#include "runtime/vehicle/port_split.h"
#include "tests/runtime/port_model_test_support.h"
#include "tests/support/laplace_half_car.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

using testing::LaplaceKind;
using testing::LaplaceNetlist;
using testing::Poly;
using testing::poly_add;
using testing::poly_mul;
using testing::poly_scale;

// Compares the state space, the direct solve and the netlist solve at 12 random points.
void expect_matches_netlist(const VehicleParameters& p, const std::vector<PortOperator>& pipelines,
                            const LaplaceNetlist& net, Eigen::Index expected_states) {
  const StateSpace ss = half_car_port_state_space(p, pipelines);
  EXPECT_EQ(ss.num_states(), expected_states);
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  for (int point = 0; point < 12; ++point) {
    const std::complex<double> s = testing::random_test_point(rng);
    const Eigen::MatrixXcd reference = testing::laplace_half_car_response(p, net, s);
    EXPECT_LE(testing::scaled_difference(frequency_response(ss, s), reference), 1e-9)
        << "state space at s = " << s << testing::seed_note(seed);
    EXPECT_LE(
        testing::scaled_difference(half_car_port_frequency_response(p, pipelines, s), reference),
        1e-9)
        << "direct solve at s = " << s << testing::seed_note(seed);
  }
}

PortOperator symmetric(std::vector<Chamber> chambers, Poly den, Poly h00, Poly h01, Poly h11) {
  return PortOperator{std::move(chambers), std::move(den), {h00, h01, h01, h11}};
}

PortOperator benchmark_B(const VehicleParameters& p) {
  const Poly G{1.0 / p.C_A, p.R_a};  // G = R_a s + 1/C_A
  return symmetric({Chamber::LeftLower, Chamber::RightUpper}, {1.0}, poly_add(G, {0.0, p.R_l}), G,
                   poly_add(G, {0.0, p.R_u}));
}

TEST(HalfCarPortLaplace, BenchmarkHisMatchesTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const Poly G{1.0 / p.C_A, p.R_a};
  const PortOperator A = symmetric({Chamber::LeftUpper, Chamber::RightLower}, {1.0},
                                   poly_add(G, {0.0, p.R_u}), G, poly_add(G, {0.0, p.R_l}));
  expect_matches_netlist(p, {A, benchmark_B(p)}, testing::laplace_benchmark_his(p), 8);
}

// R_Au replaced by an inertance in series with R: H_00 gains I s^2 (mass, no states).
TEST(HalfCarPortLaplace, InertanceInSeriesWithTheUpperValveMatchesTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double I = 5e6;
  LaplaceNetlist net = testing::laplace_benchmark_his(p);
  net.elements[0] = {LaplaceKind::R, 1, 9, p.R_u};
  net.elements.push_back({LaplaceKind::I, 9, 3, I});
  const Poly G{1.0 / p.C_A, p.R_a};
  const PortOperator A = symmetric({Chamber::LeftUpper, Chamber::RightLower}, {1.0},
                                   poly_add(G, {0.0, p.R_u, I}), G, poly_add(G, {0.0, p.R_l}));
  expect_matches_netlist(p, {A, benchmark_B(p)}, net, 8);
}

// A compliance c from the LeftUpper port node to the reference. With Z0 = [[a, b], [b, d]] the
// benchmark pipeline and a' = C_A s a, b' = C_A s b, d' = C_A s d (polynomials),
// Z = (Z0^-1 + diag(c s, 0))^-1 gives H = s Z over den = C_A + c a':
// H_00 = a', H_01 = b', H_11 = d' + c s b' (R_u + R_l) + c C_A R_u R_l s^2.
TEST(HalfCarPortLaplace, CompliancesAtTheValveNodeMatchTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double c = 2e-11;
  LaplaceNetlist net = testing::laplace_benchmark_his(p);
  net.elements.push_back({LaplaceKind::C, 1, 0, c});
  const Poly b1{1.0, p.C_A * p.R_a};                   // b' = 1 + C_A R_a s
  const Poly a1 = poly_add(b1, {0.0, p.C_A * p.R_u});  // a' = b' + C_A R_u s
  const Poly d1 = poly_add(b1, {0.0, p.C_A * p.R_l});
  const Poly den = poly_add({p.C_A}, poly_scale(a1, c));
  const Poly h11 = poly_add(poly_add(d1, poly_scale(poly_mul({0.0, 1.0}, b1), c * (p.R_u + p.R_l))),
                            {0.0, 0.0, c * p.C_A * p.R_u * p.R_l});
  const PortOperator A = symmetric({Chamber::LeftUpper, Chamber::RightLower}, den, a1, b1, h11);
  expect_matches_netlist(p, {A, benchmark_B(p)}, net, 9);
}

// R_Aa and R_Ba replaced by C | (R + I): G = 1/C_A + s Z_N, s Z_N = (I s^2 + R s)/(I C s^2 + R C s
// + 1); H = s diag(valves) + G 1 1^T over den = C_A (I C s^2 + R C s + 1). Two states each.
TEST(HalfCarPortLaplace, DualSpringInletsInBothPipelinesMatchTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double R = 1e8, I = 1e6, C = 1e-11;
  LaplaceNetlist net = testing::laplace_benchmark_his(p);
  for (const int X : {0, 1}) {
    const int inlet = 3 + 4 * X, accumulator = 4 + 4 * X, mid = 9 + X;
    net.elements[static_cast<std::size_t>(2 + 4 * X)] = {LaplaceKind::C, inlet, accumulator, C};
    net.elements.push_back({LaplaceKind::R, inlet, mid, R});
    net.elements.push_back({LaplaceKind::I, mid, accumulator, I});
  }
  const Poly q{1.0, R * C, I * C};
  const Poly den = poly_scale(q, p.C_A);
  const Poly G = poly_add(q, poly_scale({0.0, R, I}, p.C_A));  // numerator of G over den
  auto pipeline = [&](std::vector<Chamber> ch, double r0, double r1) {
    return symmetric(std::move(ch), den, poly_add(G, poly_mul({0.0, r0}, den)), G,
                     poly_add(G, poly_mul({0.0, r1}, den)));
  };
  expect_matches_netlist(p,
                         {pipeline({Chamber::LeftUpper, Chamber::RightLower}, p.R_u, p.R_l),
                          pipeline({Chamber::LeftLower, Chamber::RightUpper}, p.R_l, p.R_u)},
                         net, 12);
}

// Inertances in series with both valves of pipeline A (a two-site placement): H_00 and H_11 gain
// I_u s^2 and I_l s^2.
TEST(HalfCarPortLaplace, InertancesAtBothValvesMatchTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double Iu = 4e6, Il = 9e6;
  LaplaceNetlist net = testing::laplace_benchmark_his(p);
  net.elements[0] = {LaplaceKind::R, 1, 9, p.R_u};
  net.elements.push_back({LaplaceKind::I, 9, 3, Iu});
  net.elements[1] = {LaplaceKind::I, 2, 3, Il};  // R_Al replaced by the inertance alone
  const Poly G{1.0 / p.C_A, p.R_a};
  const PortOperator A = symmetric({Chamber::LeftUpper, Chamber::RightLower}, {1.0},
                                   poly_add(G, {0.0, p.R_u, Iu}), G, poly_add(G, {0.0, 0.0, Il}));
  expect_matches_netlist(p, {A, benchmark_B(p)}, net, 8);
}

// One pipeline joining all four chambers: valves R_j into a common node, then C | (R + I) in
// series with C_A to the reference; H = s diag(R_j) + G 1 1^T with G as in the dual-spring test.
// The rank-one remainder keeps 2 states for 4 ports.
TEST(HalfCarPortLaplace, FourPortPipelineMatchesTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double R = 2e8, I = 3e6, C = 2e-11, valves[4] = {1e9, 2e9, 3e9, 4e9};
  const Chamber chambers[4] = {Chamber::LeftUpper, Chamber::LeftLower, Chamber::RightUpper,
                               Chamber::RightLower};
  LaplaceNetlist net;
  for (int j = 0; j < 4; ++j) {
    net.elements.push_back({LaplaceKind::R, j + 1, 5, valves[j]});
    net.ports.push_back({j + 1, chambers[j]});
  }
  net.elements.push_back({LaplaceKind::C, 5, 6, C});
  net.elements.push_back({LaplaceKind::R, 5, 7, R});
  net.elements.push_back({LaplaceKind::I, 7, 6, I});
  net.elements.push_back({LaplaceKind::C, 6, 0, p.C_A});
  const Poly q{1.0, R * C, I * C};
  const Poly den = poly_scale(q, p.C_A);
  const Poly G = poly_add(q, poly_scale({0.0, R, I}, p.C_A));
  PortOperator h{{chambers[0], chambers[1], chambers[2], chambers[3]}, den, {}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      h.num.push_back(i == j ? poly_add(G, poly_mul({0.0, valves[i]}, den)) : G);
    }
  }
  expect_matches_netlist(p, {h}, net, 10);
}

// Four one-port pipelines, each chamber with its own valve and accumulator: H = R s + 1/C.
TEST(HalfCarPortLaplace, OnePortPipelinePerChamberMatchesTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double valves[4] = {1e9, 2e9, 3e9, 4e9}, compliances[4] = {1e-9, 2e-9, 5e-10, 1.5e-9};
  const Chamber chambers[4] = {Chamber::RightLower, Chamber::LeftUpper, Chamber::RightUpper,
                               Chamber::LeftLower};
  LaplaceNetlist net;
  std::vector<PortOperator> pipelines;
  for (int j = 0; j < 4; ++j) {
    net.elements.push_back({LaplaceKind::R, 2 * j + 1, 2 * j + 2, valves[j]});
    net.elements.push_back({LaplaceKind::C, 2 * j + 2, 0, compliances[j]});
    net.ports.push_back({2 * j + 1, chambers[j]});
    pipelines.push_back({{chambers[j]}, {1.0}, {{1.0 / compliances[j], valves[j]}}});
  }
  expect_matches_netlist(p, pipelines, net, 8);
}

// A compliance c from the node where the valves meet (N_A) to the reference: it is in parallel
// with the accumulator branch, Z_b' = Z_b / (1 + c s Z_b), so G' = s Z_b' = G / (1 + c G) with
// G = R_a s + 1/C_A: G' = (1 + C_A R_a s) / (C_A + c + c C_A R_a s), the benchmark form with one
// state per pipeline.
TEST(HalfCarPortLaplace, ComplianceAtTheValveJunctionMatchesTheNetlistSolve) {
  const VehicleParameters p = VehicleParameters::defaults();
  const double c = 3e-10;
  LaplaceNetlist net = testing::laplace_benchmark_his(p);
  net.elements.push_back({LaplaceKind::C, 3, 0, c});
  const BranchOperator G{{1.0, p.C_A * p.R_a}, {p.C_A + c, c * p.C_A * p.R_a}};
  expect_matches_netlist(p, {port_operator_from_branch(p, G, 'A'), benchmark_B(p)}, net, 9);
}

}  // namespace
}  // namespace hisnet::runtime
