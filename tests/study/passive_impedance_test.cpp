// The passive parametrisation (runtime/models/passive_impedance.h) and the networks' storage
// forms (study/network_storage_form.h): passive at every parameter value, and covering every
// series-parallel network of R=1,I=1,C=1 exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>

#include "network/sp_network.h"
#include "runtime/models/network_model.h"
#include "runtime/models/passive_impedance.h"
#include "runtime/vehicle/parameters.h"
#include "study/network_storage_form.h"

namespace hisnet::study {
namespace {

using runtime::PassiveImpedanceFamily;
using runtime::PassiveRealisation;

constexpr double kZ0 = 1e8, kW0 = 20.0;

TEST(PassiveImpedance, IsPassiveAtRandomParameterValues) {
  const unsigned seed = 20261225;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n <= 4; ++n) {
    for (const bool improper : {false, true}) {
      if (n == 0 && !improper) continue;
      const PassiveImpedanceFamily family(n, improper, kZ0, kW0);
      ASSERT_EQ(static_cast<int>(family.parameter_names().size()), family.parameter_count());
      for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> x(static_cast<std::size_t>(family.parameter_count()));
        for (double& v : x) v = 0.6 * u(rng);
        const PassiveRealisation r = family.realise(x);
        // The positive-real lemma with the identity storage, to rounding of the entries.
        const double scale = 1.0 + r.A.norm() + r.b.squaredNorm() + r.c.squaredNorm() + r.d;
        EXPECT_LE(runtime::storage_violation(r), 1e-12 * scale)
            << "seed " << seed << " n " << n << " improper " << improper << " trial " << trial;
        // Independently: Re Z(jw) >= 0 on a dense grid, from the polynomials.
        const runtime::ImpedancePolynomials z = runtime::impedance_polynomials(r);
        EXPECT_GE(runtime::min_real_part_ratio(z, 1e-3, 1e5, 400), -1e-7)
            << "seed " << seed << " n " << n << " improper " << improper << " trial " << trial;
        // The polynomials are the realisation's Z.
        const std::complex<double> s(0.3 * kW0, 1.7 * kW0);
        const std::complex<double> direct = runtime::impedance(r, s);
        const std::complex<double> ratio =
            runtime::evaluate(z.num, s) / runtime::evaluate(z.den, s);
        EXPECT_LE(std::abs(direct - ratio), 1e-8 * (std::abs(direct) + 1.0))
            << "seed " << seed << " n " << n << " trial " << trial;
      }
    }
  }
}

TEST(PassiveImpedance, ANonPassiveRealisationIsFlaggedByBothChecks) {
  PassiveRealisation r;  // 1 / (s - 1) + 0.1: an unstable pole
  r.A = Eigen::MatrixXd::Constant(1, 1, 1.0);
  r.b = Eigen::VectorXd::Constant(1, 1.0);
  r.c = r.b;
  r.d = 0.1;
  EXPECT_GT(runtime::storage_violation(r), 0.0);
  EXPECT_LT(runtime::min_real_part_ratio(runtime::impedance_polynomials(r), 1e-2, 1e2, 200), 0.0);
  const PassiveImpedanceFamily family(1, false, 1.0, 1.0);
  EXPECT_FALSE(family.parameters_of(r).has_value());
}

// Z_N(s) of a generated model: G(s) = s Z_N + 1/C_A.
std::complex<double> generated_impedance(const runtime::NetworkModel& m,
                                         const std::vector<double>& bound, double C_A,
                                         std::complex<double> s) {
  return (runtime::evaluate_branch(m.branch(bound), s) - 1.0 / C_A) / s;
}

TEST(NetworkStorageForm, ReproducesEveryCandidatesImpedanceAndIsPassiveWithTheIdentityStorage) {
  const unsigned seed = 17;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto vehicle = runtime::VehicleParameters::defaults();
  int compared = 0;
  for (const runtime::NetworkModel& m : runtime::NetworkModel::builtin()) {
    if (m.id() == "benchmark") continue;
    const SpNetwork net = parse_sp_network(m.expr());
    for (int trial = 0; trial < 10; ++trial) {
      std::map<std::string, double> values;
      for (const std::string& p : m.parameters()) {
        const char k = p[0];
        const double lo = k == 'R' ? 1e6 : k == 'I' ? 1e5 : p == "C_A" ? 5e-11 : 1e-11;
        const double hi = k == 'R' ? 1e10 : k == 'I' ? 1e9 : p == "C_A" ? 2e-9 : 1e-8;
        values[p] = lo * std::pow(hi / lo, u(rng));
      }
      const PassiveRealisation r = storage_form(net, values);
      const std::vector<double> bound = m.bind(vehicle, values);
      const double scale = 1.0 + r.A.norm() + r.b.squaredNorm() + r.d;
      EXPECT_LE(runtime::storage_violation(r), 1e-9 * scale) << m.id() << " seed " << seed;
      for (const std::complex<double> s : {std::complex<double>(0, 3.0), {2.0, 40.0}, {0, 300.0}}) {
        const std::complex<double> want = generated_impedance(m, bound, values["C_A"], s);
        EXPECT_LE(std::abs(runtime::impedance(r, s) - want), 1e-8 * std::abs(want))
            << m.id() << " " << m.expr() << " s = " << s << " seed " << seed << " trial " << trial;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 17 * 10 * 3);  // N1 .. N17
}

TEST(PassiveImpedance, ItsParametersReproduceN17AtItsOptimum) {
  // N17 = C | (R + I) at the study's optimum (docs/BENCHMARKS.md): two states, no L term.
  const std::map<std::string, double> values{
      {"R", 6.168e8}, {"I", 9.459e7}, {"C", 4.975e-10}, {"C_A", 1.459e-9}};
  const PassiveRealisation r = storage_form(parse_sp_network("C | (R + I)"), values);
  const PassiveImpedanceFamily family(2, false, kZ0, kW0);
  const auto u = family.parameters_of(r);
  ASSERT_TRUE(u.has_value());
  for (const double x : *u) EXPECT_LE(std::abs(x), 1.0);
  const PassiveRealisation back = family.realise(*u);
  const runtime::NetworkModel m = runtime::NetworkModel::find_builtin("N17");
  const std::vector<double> bound = m.bind(runtime::VehicleParameters::defaults(), values);
  for (const double w : {0.5, 5.0, 50.0, 500.0}) {
    const std::complex<double> s(0.1 * w, w);
    const std::complex<double> want = generated_impedance(m, bound, values.at("C_A"), s);
    EXPECT_LE(std::abs(runtime::impedance(back, s) - want), 1e-9 * std::abs(want)) << w;
  }
}

}  // namespace
}  // namespace hisnet::study
