// A netlist in place of the accumulator-inlet resistance (codegen::model_for_netlist): a netlist
// written for a series-parallel candidate gives the checked-in candidate's transfer functions;
// a bridge (not series-parallel) gives the branch operator of an independent numeric nodal
// solve and the transfer functions of the Laplace-domain solve for it; bad branch netlists are
// clear errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "codegen/models/model_compiler.h"
#include "codegen/models/netlist_branch.h"
#include "network/errors.h"
#include "runtime/vehicle/half_car_frequency_response.h"
#include "tests/models/exact_evaluation.h"

namespace hisnet {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;
using cd = std::complex<double>;

codegen::ModelCompilerOptions options() {
  codegen::ModelCompilerOptions o;
  o.jit.cache_dir = ::testing::TempDir() + "hisnet-netlist-branch-jit";
  return o;
}

// The frequencies compared: 0.1 Hz to 100 Hz.
const std::vector<double>& frequencies() {
  static const std::vector<double> f{0.1, 0.7, 1.3, 4.0, 11.0, 30.0, 100.0};
  return f;
}

// max over entries of |a - b| / scale, entries that vanish by symmetry measured against their
// row's magnitude (as in generated_vs_numeric_test.cpp).
double relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  double worst = 0;
  for (Eigen::Index o = 0; o < b.rows(); ++o) {
    const double row = b.row(o).cwiseAbs().maxCoeff();
    for (Eigen::Index u = 0; u < b.cols(); ++u) {
      worst = std::max(worst, std::abs(a(o, u) - b(o, u)) / (std::abs(b(o, u)) + 1e-7 * row));
    }
  }
  return worst;
}

constexpr const char* kN17Netlist =
    "# N17, C | (R + I), as a netlist\n"
    "C a 0 1e-10\n"
    "R a m 1e8\n"
    "I m 0 1e6\n"
    "port P a\n";

TEST(NetlistBranch, SeriesParallelNetlistEqualsTheCheckedInCandidate) {
  const VehicleParameters v = VehicleParameters::defaults();
  const NetworkModel netlist =
      codegen::model_for_netlist(Netlist::parse(kN17Netlist, "n17.net"), "n17", options());
  EXPECT_EQ(netlist.expr(), "netlist n17.net");
  EXPECT_EQ(netlist.parameters(), (std::vector<std::string>{"R", "I", "C", "C_A"}));
  const NetworkModel n17 = NetworkModel::find_builtin("N17");
  // The netlist's values are the model's defaults: bind() needs nothing else.
  const auto tm_netlist = netlist.transfer_matrix(v, netlist.bind(v, {}));
  const auto tm_n17 = n17.transfer_matrix(v, n17.bind(v, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}}));
  for (double f : frequencies()) {
    const cd s(0, 2 * M_PI * f);
    EXPECT_LE(relative_difference(tm_netlist.evaluate(s), tm_n17.evaluate(s)), 1e-10) << f;
  }
  // A value set by the caller wins over the netlist's.
  const auto tm_r = netlist.transfer_matrix(v, netlist.bind(v, {{"R", 3e8}}));
  const auto tm_n17_r = n17.transfer_matrix(v, n17.bind(v, {{"R", 3e8}, {"I", 1e6}, {"C", 1e-10}}));
  EXPECT_LE(relative_difference(tm_r.evaluate(cd(0, 9.42)), tm_n17_r.evaluate(cd(0, 9.42))), 1e-10);
}

// A Wheatstone bridge (not series-parallel): R1 a-b, R2 a-c, the compliance C5 across b-c,
// R3 b-0, the inertance I4 c-0; the port at a.
constexpr const char* kBridgeNetlist =
    "R1 a b 1e8\n"
    "R2 a c 2e8\n"
    "C5 b c 1e-10\n"
    "R3 b 0 2e8\n"
    "I4 c 0 1e6\n"
    "port P a\n";

// Z_N(s) of the bridge by a numeric nodal solve (nodes a, b, c; unit flow into a).
cd bridge_impedance(cd s) {
  const double R1 = 1e8, R2 = 2e8, C5 = 1e-10, R3 = 2e8, I4 = 1e6;
  const cd y1 = 1.0 / R1, y2 = 1.0 / R2, y5 = C5 * s, y3 = 1.0 / R3, y4 = 1.0 / (I4 * s);
  Eigen::Matrix3cd Y;
  Y << y1 + y2, -y1, -y2,      //
      -y1, y1 + y5 + y3, -y5,  //
      -y2, -y5, y2 + y5 + y4;
  const Eigen::Vector3cd q(1.0, 0.0, 0.0);
  return Y.partialPivLu().solve(q)(0);
}

TEST(NetlistBranch, BridgeMatchesAnIndependentNodalSolveAndTheLaplaceDomainSolve) {
  const VehicleParameters v = VehicleParameters::defaults();
  const NetworkModel model =
      codegen::model_for_netlist(Netlist::parse(kBridgeNetlist, "bridge.net"), "bridge", options());
  EXPECT_EQ(model.parameters(), (std::vector<std::string>{"R1", "R2", "R3", "I4", "C5", "C_A"}));
  const auto bound = model.bind(v, {});
  const auto g = model.branch(bound);
  const auto tm = model.transfer_matrix(v, bound);
  for (double f : frequencies()) {
    const cd s(0, 2 * M_PI * f);
    // G = s Z_N + 1/C_A (docs/MODEL.md §3.4).
    const cd expected = s * bridge_impedance(s) + 1.0 / v.C_A;
    const cd got = runtime::evaluate_branch(g, s);
    EXPECT_LE(std::abs(got - expected) / std::abs(expected), 1e-12) << f;
    const Eigen::MatrixXcd laplace = runtime::half_car_frequency_response(v, g, g, s);
    EXPECT_LE(relative_difference(tm.evaluate(s), laplace), 1e-9) << f;
  }
  // Its exact branch Jacobian equals GiNaC's derivative of the netlist's closed form.
  ASSERT_TRUE(model.has_branch_jacobian());
  std::vector<double> jacobian;
  model.branch_jacobian(bound, jacobian);
  symbolic::SymbolTable t;
  const auto closed =
      codegen::netlist_branch_operator(Netlist::parse(kBridgeNetlist, "bridge.net"), t);
  const auto& params = model.parameters();
  const int deg_p = NetworkModel::builtin_host().deg_p;  // the host serving the bridge
  ASSERT_EQ(jacobian.size(), static_cast<size_t>(model.branch_coefficient_count()) * params.size());
  GiNaC::exmap point;
  for (size_t j = 0; j < params.size(); ++j) point[t.get(params[j])] = testing::exact(bound[j]);
  for (int i = 0; i < model.branch_coefficient_count(); ++i) {
    const GiNaC::ex c = i <= deg_p ? closed.P.coefficient(i) : closed.Q.coefficient(i - deg_p - 1);
    testing::ExactEvaluator eval(point);
    std::vector<double> expected;
    double row = 0;
    for (const auto& p : params) {
      expected.push_back(eval(c.diff(t.get(p))).to_double());
      row = std::max(row, std::abs(expected.back()));
    }
    for (size_t j = 0; j < params.size(); ++j) {
      const double got = jacobian[static_cast<size_t>(i) * params.size() + j];
      EXPECT_LE(std::abs(got - expected[j]), 1e-10 * (std::abs(expected[j]) + 1e-13 * row))
          << "d out[" << i << "] / d " << params[j];
    }
  }
}

void expect_error_containing(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing: " << fragment;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(NetlistBranchErrors, MoreThanOnePortListsThem) {
  const Netlist net = Netlist::parse(
      "R1 a 0 1e8\nR2 b 0 1e8\nR3 c 0 1e8\nport A1 a\nport A2 b\nport B1 c\n", "three.net");
  symbolic::SymbolTable t;
  EXPECT_THROW(codegen::netlist_branch_impedance(net, t), TopologyError);
  expect_error_containing([&] { codegen::netlist_branch_impedance(net, t); },
                          "a branch network needs exactly one port");
  expect_error_containing([&] { codegen::netlist_branch_impedance(net, t); },
                          "three.net has 3: A1, A2, B1");
}

TEST(NetlistBranchErrors, NoPort) {
  // The parser already refuses a netlist without ports; a netlist built in code gets the
  // branch's own message.
  EXPECT_THROW(Netlist::parse("R1 a 0 1e8\nR2 a 0 1e8\n", "none.net"), TopologyError);
  Netlist net;
  net.add_element({"R1", ElementKind::Resistance, "a", "0", "R1", 1e8, 1, 1});
  net.add_element({"R2", ElementKind::Resistance, "a", "0", "R2", 1e8, 2, 1});
  symbolic::SymbolTable t;
  EXPECT_THROW(codegen::netlist_branch_impedance(net, t), TopologyError);
  expect_error_containing([&] { codegen::netlist_branch_impedance(net, t); }, "has 0");
}

TEST(NetlistBranchErrors, ParameterNamedCAClashesWithTheAccumulator) {
  const Netlist net = Netlist::parse("R a b 1e8\nC_A b 0\nport P a\n", "accumulator.net");
  symbolic::SymbolTable t;
  EXPECT_THROW(codegen::netlist_branch_impedance(net, t), ValueError);
  expect_error_containing([&] { codegen::netlist_branch_impedance(net, t); },
                          "accumulator.net:2: element C_A uses the parameter name C_A");
  const Netlist shared = Netlist::parse("R a b 1e8\nC1 b 0 C_A\nport P a\n", "shared.net");
  expect_error_containing([&] { codegen::netlist_branch_impedance(shared, t); },
                          "shared.net:2: element C1 uses the parameter name C_A");
}

TEST(NetlistBranchErrors, ElementNamedLikeAVehicleParameterIsAmbiguous) {
  // --set R_u=... addresses the vehicle's valve resistance; an element R_u could not be set.
  const Netlist net = Netlist::parse("R_u a b 1e8\nC1 b 0 1e-10\nport P a\n", "valve.net");
  try {
    (void)codegen::model_for_netlist(net, "valve", options());
    ADD_FAILURE() << "expected an error for the element R_u";
  } catch (const hisnet::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("element parameter 'R_u' has the name of a vehicle "
                                         "parameter"),
              std::string::npos)
        << e.what();
  }
}

TEST(NetlistBranchErrors, OpenCircuitPortHasNoImpedance) {
  Netlist net;  // R1 || R2 between a and b, nothing to the reference; the port is a to 0
  net.add_element({"R1", ElementKind::Resistance, "a", "b", "R1", 1e8, 1, 1});
  net.add_element({"R2", ElementKind::Resistance, "a", "b", "R2", 1e8, 2, 1});
  net.add_port({"P", "a", "0", 3, 1});
  symbolic::SymbolTable t;
  EXPECT_THROW(codegen::netlist_branch_impedance(net, t), SingularNetworkError);
  expect_error_containing([&] { codegen::netlist_branch_impedance(net, t); },
                          "its impedance does not exist");
}

TEST(NetlistBranchErrors, DegreesAboveTheHostAreNamed) {
  const Netlist net = Netlist::parse(kBridgeNetlist, "bridge.net");
  EXPECT_THROW(codegen::netlist_branch_function("branch", net, 1, 1), ValueError);
  expect_error_containing([&] { codegen::netlist_branch_function("branch", net, 1, 1); },
                          "needs a host of degrees 3/2");
}

}  // namespace
}  // namespace hisnet
