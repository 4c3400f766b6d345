// The generated transfer functions equal two independent numeric computations: the Laplace-
// domain system of docs/MODEL.md §2 solved per frequency (Eigen), and the state-space frequency
// response C (sI − A)⁻¹ B + D + s D1, to 1e-9 relative.
#include <gtest/gtest.h>

#include <random>

#include "runtime/models/network_model.h"
#include "runtime/vehicle/half_car_frequency_response.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;

std::map<std::string, double> typical_values(const NetworkModel& m) {
  std::map<std::string, double> v;
  for (const auto& p : m.parameters()) {
    if (p == "C_A") continue;
    v[p] = p[0] == 'R' ? 1.2e8 : p[0] == 'I' ? 8e5 : 2e-10;
  }
  return v;
}

TEST(GeneratedVsNumeric, TransferFunctionsMatchLaplaceSolveAndStateSpace) {
  const VehicleParameters v = VehicleParameters::defaults();
  for (const NetworkModel& model : NetworkModel::builtin()) {
    const auto bound = model.bind(
        v, model.id() == "benchmark" ? std::map<std::string, double>{} : typical_values(model));
    const auto tm = model.transfer_matrix(v, bound);
    const auto g = model.branch(bound);
    const auto ss = model.state_space(v, bound);
    for (double f : {0.1, 0.5, 1.3, 4.0, 11.0, 30.0, 100.0}) {
      const std::complex<double> s(0, 2 * M_PI * f);
      const Eigen::MatrixXcd a = tm.evaluate(s);
      const Eigen::MatrixXcd b = runtime::half_car_frequency_response(v, g, g, s);
      const Eigen::MatrixXcd c = runtime::frequency_response(ss, s);
      for (int o = 0; o < 9; ++o) {
        // Entries that vanish by symmetry (e.g. heave from a roll moment) are compared with
        // their row's magnitude; all others relative to themselves.
        const double row = b.row(o).cwiseAbs().maxCoeff();
        for (int u = 0; u < 3; ++u) {
          const double scale = std::abs(b(o, u)) + 1e-7 * row;
          EXPECT_LE(std::abs(a(o, u) - b(o, u)) / scale, 1e-9)
              << model.id() << " " << model.expr() << " o=" << o << " u=" << u << " f=" << f;
          EXPECT_LE(std::abs(c(o, u) - b(o, u)) / scale, 1e-9)
              << model.id() << " state space o=" << o << " u=" << u << " f=" << f;
        }
      }
    }
  }
}

TEST(HalfCarPhysics, StaticRollComplianceOfTheBenchmark) {
  // θ/M_x at s → 0 = 1/(2 l² K_e) + 1/(2 l² k_t), K_e = k + (A_u + A_l)²/C_A per station
  // (springs and accumulators in series with the tyres; symmetric vehicle).
  const VehicleParameters v = VehicleParameters::defaults();
  const NetworkModel model = NetworkModel::find_builtin("benchmark");
  const auto tm = model.transfer_matrix(v, model.bind(v, {}));
  const double Al = M_PI * v.D_b * v.D_b / 4, Au = M_PI * (v.D_b * v.D_b - v.D_r * v.D_r) / 4;
  const double Ke = v.k_L + (Au + Al) * (Au + Al) / v.C_A;
  const double l = v.l_L;
  const double expected = 1 / (2 * l * l * Ke) + 1 / (2 * l * l * v.k_tL);
  const double got = tm.evaluate(1, 2, {0.0, 0.0}).real();
  EXPECT_NEAR(got / expected, 1.0, 1e-12);
}

TEST(HalfCarPhysics, SymmetricVehicleGivesMirrorResponses) {
  const VehicleParameters v = VehicleParameters::defaults();
  for (const char* id : {"benchmark", "N12", "N17"}) {
    const NetworkModel model = NetworkModel::find_builtin(id);
    const auto tm = model.transfer_matrix(
        v, model.bind(v, id == std::string("benchmark") ? std::map<std::string, double>{}
                                                        : typical_values(model)));
    for (double f : {0.7, 3.0, 12.0}) {
      const std::complex<double> s(0, 2 * M_PI * f);
      // z_rL → F_L equals z_rR → F_R; z_rL → F_tL equals z_rR → F_tR.
      EXPECT_LE(
          std::abs(tm.evaluate(5, 0, s) - tm.evaluate(6, 1, s)) / std::abs(tm.evaluate(6, 1, s)),
          1e-12)
          << id;
      EXPECT_LE(
          std::abs(tm.evaluate(7, 0, s) - tm.evaluate(8, 1, s)) / std::abs(tm.evaluate(8, 1, s)),
          1e-12)
          << id;
    }
  }
}

}  // namespace
}  // namespace hisnet
