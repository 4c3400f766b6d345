// The exact state-space derivatives of every checked-in model (NetworkModel::
// state_space_with_derivatives, runtime/vehicle/half_car_sensitivity.h) against central differences
// of the ordinary model path: the frequency response H(s) is realisation-independent, so its
// derivative from (A, B, C, D, D1, dA, ...) must equal the difference quotient of
// state_space()'s H(s), whatever realisation either uses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {
namespace {

// dH = dC X B + C X dA X B + C X dB + dD + s dD1 with X = (sI - A)^-1.
Eigen::MatrixXcd frequency_response_derivative(const StateSpace& ss, const StateSpaceDerivative& d,
                                               std::complex<double> s) {
  const Eigen::Index n = ss.num_states();
  const Eigen::MatrixXcd M =
      s * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<std::complex<double>>();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(M);
  const Eigen::MatrixXcd XB = lu.solve(ss.B.cast<std::complex<double>>());
  const Eigen::MatrixXcd XdB = lu.solve(d.B.cast<std::complex<double>>());
  const Eigen::MatrixXcd XdAXB = lu.solve(d.A.cast<std::complex<double>>() * XB);
  return d.C.cast<std::complex<double>>() * XB + ss.C.cast<std::complex<double>>() * (XdAXB + XdB) +
         d.D.cast<std::complex<double>>() + s * d.D1.cast<std::complex<double>>();
}

TEST(StateSpaceDerivative, EveryCheckedInModelMatchesCentralDifferencesOfItsFrequencyResponse) {
  const auto vehicle = VehicleParameters::defaults();
  const std::uint64_t seed = 20261217;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> spread(-0.7, 0.7);
  // Values around typical optima (R ~ 1e8 Pa s/m^3, I ~ 1e7 kg/m^4, C ~ 5e-10 m^3/Pa).
  auto typical = [&](const std::string& name) {
    const double base = name == "C_A"    ? vehicle.C_A
                        : name[0] == 'R' ? 3e8
                        : name[0] == 'I' ? 2e7
                                         : 5e-10;
    return base * std::exp(spread(rng));
  };
  int checked = 0;
  for (const NetworkModel& m : NetworkModel::builtin()) {
    ASSERT_TRUE(m.has_branch_jacobian()) << m.id();
    for (int point = 0; point < 2; ++point) {
      std::vector<double> v;
      for (const auto& p : m.parameters()) v.push_back(typical(p));
      StateSpace ss;
      std::vector<StateSpaceDerivative> dss;
      m.state_space_with_derivatives(vehicle, v, ss, dss);
      ASSERT_EQ(dss.size(), v.size());
      const StateSpace plain = m.state_space(vehicle, v);
      for (const double w : {0.3, 6.0, 60.0, 600.0}) {
        const std::complex<double> s(0.0, w);
        const Eigen::MatrixXcd H = frequency_response(ss, s);
        // The smooth realisation has the outputs of the ordinary one.
        EXPECT_LE((H - frequency_response(plain, s)).norm(), 1e-9 * H.norm())
            << m.id() << " seed " << seed;
        for (std::size_t j = 0; j < v.size(); ++j) {
          const double h = 1e-5;
          std::vector<double> up = v, down = v;
          up[j] *= std::exp(h);
          down[j] *= std::exp(-h);
          // d H / d log v_j by central differences of the ordinary path.
          const Eigen::MatrixXcd fd = (frequency_response(m.state_space(vehicle, up), s) -
                                       frequency_response(m.state_space(vehicle, down), s)) /
                                      (2.0 * h);
          const Eigen::MatrixXcd exact = frequency_response_derivative(ss, dss[j], s) * v[j];
          EXPECT_LE((exact - fd).norm(), 1e-6 * H.norm() + 1e-6 * fd.norm())
              << m.id() << " " << m.parameters()[j] << " w = " << w << " seed " << seed
              << "\nexact\n"
              << exact << "\nfd\n"
              << fd;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(StateSpaceDerivative, AModelWithoutABranchJacobianIsAClearError) {
  const NetworkModel b = NetworkModel::find_builtin("N12");
  const NetworkModel plain(b.id(), b.expr(), b.parameters(), nullptr,
                           NetworkModel::builtin_host());  // no Jacobian (and never
                                                           // evaluated: it throws first)
  StateSpace ss;
  std::vector<StateSpaceDerivative> dss;
  try {
    plain.state_space_with_derivatives(VehicleParameters::defaults(), {1e8, 1e7, 5e-10, 2e-10}, ss,
                                       dss);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no branch Jacobian"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hisnet::runtime
