// Passivity and reciprocity of port impedances (runtime/vehicle/port_passivity.h) on random
// R/I/C hosts solved by the independent netlist solver, and on port operators.

#include <gtest/gtest.h>

#include <complex>
#include <random>

#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/port_passivity.h"
#include "runtime/vehicle/port_split.h"
#include "tests/support/laplace_half_car.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

TEST(PortPassivity, RandomRlcHostsArePassiveAndReciprocal) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 rng(seed);
  const std::vector<double> grid = log_omega_grid(0.1, 1e4, 60);
  for (int trial = 0; trial < 40; ++trial) {
    const int ports = 1 + trial % 4;
    const int nodes = ports + std::uniform_int_distribution<int>(0, 4)(rng);
    const testing::LaplaceNetlist net = testing::random_laplace_network(
        rng, nodes, std::uniform_int_distribution<int>(0, 5)(rng), ports);
    const PortPassivityReport r = assess_port_impedance(
        [&net](double w) {
          return testing::laplace_port_impedance(net, {0.0, w});
        },
        grid);
    EXPECT_TRUE(r.passive(1e-9)) << "trial " << trial << ": min relative eigenvalue "
                                 << r.min_relative_eigenvalue << " at " << r.omega_at_min
                                 << " rad/s" << testing::seed_note(seed);
    EXPECT_TRUE(r.reciprocal(1e-9)) << "trial " << trial << ": asymmetry "
                                    << r.max_relative_asymmetry << testing::seed_note(seed);
  }
}

TEST(PortPassivity, NegativeResistanceIsReportedAsActive) {
  testing::LaplaceNetlist net;
  net.elements = {{testing::LaplaceKind::R, 1, 0, 1e9},
                  {testing::LaplaceKind::R, 1, 2, -5e8},
                  {testing::LaplaceKind::C, 2, 0, 1e-10}};
  net.ports = {{1, Chamber::LeftUpper}, {2, Chamber::RightLower}};
  const PortPassivityReport r = assess_port_impedance(
      [&net](double w) {
        return testing::laplace_port_impedance(net, {0.0, w});
      },
      log_omega_grid(0.1, 1e4, 40));
  EXPECT_FALSE(r.passive());
  EXPECT_LT(r.min_eigenvalue, 0.0);
  EXPECT_TRUE(r.reciprocal());
}

TEST(PortPassivity, NonSymmetricImpedanceIsReportedAsNonReciprocal) {
  const PortPassivityReport r = assess_port_impedance(
      [](double w) {
        Eigen::MatrixXcd Z(2, 2);
        Z << 2.0, std::complex<double>(0.0, w), 0.0, 2.0;  // a gyrator-like coupling
        return Z;
      },
      {1.0, 10.0});
  EXPECT_FALSE(r.reciprocal());
  EXPECT_NEAR(r.max_relative_asymmetry, 1.0, 1e-12);  // |10 i| / 10 at omega = 10
}

TEST(PortPassivity, BenchmarkFormPortOperatorIsPassiveAndReciprocal) {
  const VehicleParameters p = VehicleParameters::defaults();
  const BranchOperator n17 = branch_from_network_impedance({1e8, 1e6}, {1.0, 1e-3, 1e-5}, p.C_A);
  const PortPassivityReport r =
      assess_port_operator(port_operator_from_branch(p, n17, 'A'), log_omega_grid(0.1, 1e4, 50));
  EXPECT_TRUE(r.passive());
  EXPECT_TRUE(r.reciprocal());
  EXPECT_GT(r.min_eigenvalue, 0.0);  // the valves dissipate at every frequency
}

}  // namespace
}  // namespace hisnet::runtime
