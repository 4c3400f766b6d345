// The generated evaluators (host + branch) equal GiNaC's closed form of the same model at
// seeded random parameter points and frequencies (relative error ≤ 1e-10): 100 points for the
// benchmark and for each of N1..N17. GiNaC evaluates the closed form's DAG in 40-digit floats
// (the double inputs are exact in 40 digits; the cancellations of a determinant expansion cost
// far fewer than the 30 digits to spare), 6× faster than exact rationals.
#include <gtest/gtest.h>

#include <random>

#include "network/sp_network.h"
#include "runtime/models/network_model.h"
#include "runtime/vehicle/his_geometry.h"
#include "symbolic/half_car.h"
#include "symbolic/sp_impedance.h"
#include "tests/models/exact_evaluation.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;
using testing::exact;
using testing::ExactEvaluator;

// Random vehicle around the defaults (×[0.5, 2] per parameter), and random element values.
VehicleParameters random_vehicle(std::mt19937_64& rng) {
  VehicleParameters v = VehicleParameters::defaults();
  std::uniform_real_distribution<double> f(0.5, 2.0);
  for (const auto& n : VehicleParameters::names()) {
    if (n == "D_r") continue;
    v.set(n, v.get(n) * f(rng));
  }
  v.set("D_r", v.D_b * 0.4);
  return v;
}

double element_value(std::mt19937_64& rng, const std::string& name) {
  std::uniform_real_distribution<double> e(-0.5, 0.5);
  const double scale = name == "C_A"    ? 3.7e-10
                       : name[0] == 'R' ? 1e8
                       : name[0] == 'I' ? 1e6
                                        : 1e-10;
  return scale * std::pow(10.0, e(rng));
}

// One test per checked-in model, so `ctest -j` spreads the exact evaluations (each model's
// 100 points take 1-4 s).
class GeneratedVsSymbolic : public ::testing::TestWithParam<int> {};

constexpr int kCheckedInModels = 18;  // the benchmark and N1..N17

TEST(GeneratedVsSymbolicCatalogue, HasEveryCheckedInModel) {
  EXPECT_EQ(NetworkModel::builtin().size(), static_cast<std::size_t>(kCheckedInModels));
}

TEST_P(GeneratedVsSymbolic, TheModelMatchesGinacAtRandomPoints) {
  const auto seed = hisnet::testing::test_seed() + static_cast<std::uint64_t>(GetParam());
  std::mt19937_64 rng(seed);
  int points = 0;
  GiNaC::Digits = 40;
  const auto models = NetworkModel::builtin();
  ASSERT_LT(GetParam(), static_cast<int>(models.size()));
  {
    const NetworkModel& model = models[static_cast<std::size_t>(GetParam())];
    // Closed form with GiNaC: every parameter symbolic.
    symbolic::SymbolTable t;
    const SpNetwork net = parse_sp_network(model.expr());
    const auto branch = symbolic::candidate_branch(symbolic::sp_impedance(net, t), t);
    const auto tf = symbolic::derive_half_car(t, branch, branch);
    for (int trial = 0; trial < 100; ++trial, ++points) {  // per model
      const VehicleParameters v = random_vehicle(rng);
      std::map<std::string, double> values;
      for (const auto& p : model.parameters()) values[p] = element_value(rng, p);
      const auto bound = model.bind(v, values);
      const runtime::TransferMatrix generated = model.transfer_matrix(v, bound);
      GiNaC::exmap m;
      const auto geo = runtime::his_geometry(v);
      for (const auto& n : symbolic::half_car_host_parameters()) {
        const double x = n == "A_u" ? geo.A_u : n == "A_l" ? geo.A_l : v.get(n);
        m[t.get(n)] = GiNaC::ex_to<GiNaC::numeric>(exact(x).evalf());
      }
      for (const auto& [n, x] : values)
        m[t.get(n)] = GiNaC::ex_to<GiNaC::numeric>(exact(x).evalf());
      ExactEvaluator eval(m);
      const double f_hz = std::pow(10.0, std::uniform_real_distribution<double>(-1, 2)(rng));
      const std::complex<double> s(0.0, 2 * M_PI * f_hz);
      const GiNaC::numeric js = GiNaC::ex_to<GiNaC::numeric>(GiNaC::I * exact(s.imag()));
      auto poly_at = [&](const symbolic::PolynomialInS& p) {
        GiNaC::numeric acc = 0;
        const auto& c = p.coefficients();
        for (size_t k = c.size(); k-- > 0;) acc = acc * js + eval(c[k]);
        return acc;
      };
      const GiNaC::numeric den = poly_at(tf.den);
      for (int o = 0; o < 9; ++o) {
        for (int u = 0; u < 3; ++u) {
          const GiNaC::numeric q = poly_at(tf.num[o][u]) / den;
          const std::complex<double> expected(q.real().to_double(), q.imag().to_double());
          const std::complex<double> got = generated.evaluate(o, u, s);
          // Entries zero by symmetry are compared with the generated row's magnitude.
          double row = 0;
          for (int w = 0; w < 3; ++w) row = std::max(row, std::abs(generated.evaluate(o, w, s)));
          const double scale = std::abs(expected) + 1e-7 * row + 1e-300;
          ASSERT_LE(std::abs(got - expected) / scale, 1e-10)
              << model.id() << " " << model.expr() << " output " << o << " input " << u
              << " at f = " << f_hz << " Hz" << hisnet::testing::seed_note(seed);
        }
      }
    }
  }
  EXPECT_EQ(points, 100);
}

INSTANTIATE_TEST_SUITE_P(
    CheckedIn, GeneratedVsSymbolic, ::testing::Range(0, kCheckedInModels),
    [](const ::testing::TestParamInfo<int>& param) {
      return NetworkModel::builtin()[static_cast<std::size_t>(param.param)].id();
    });

}  // namespace
}  // namespace hisnet
