// The passive bound (study/passive_bound.h): below every network of its degree, passive by
// checks apart from its parametrisation, and met at degree 1 by a one-reactive-element network.
#include "study/passive_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "network/sp_network.h"
#include "runtime/errors.h"
#include "study/bound_problem.h"
#include "study/network_storage_form.h"

namespace hisnet::study {
namespace {

using runtime::NetworkModel;

struct Fixture {
  std::vector<DesignCandidate> cands;
  DesignReport design;
  Fixture() {
    for (const char* id : {"N2", "N3", "N7", "N17"}) {
      cands.push_back({NetworkModel::find_builtin(id), "", "", {}});
    }
    DesignOptions o;
    o.threads = 2;
    o.seed = 5;
    design = run_design(NetworkModel::find_builtin("benchmark"), cands,
                        runtime::VehicleParameters::defaults(), o);
  }
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

BoundOptions degree(int n, bool warm = true) {
  BoundOptions o;
  o.degree = n;
  o.evaluations = warm ? 2000 : 0;
  o.warm_starts = warm;
  return o;
}

TEST(PassiveBound, IsNoWorseThanAnyNetworkOfItsDegreeAndPassiveByIndependentChecks) {
  const Fixture& f = fixture();
  for (const int n : {1, 2}) {
    const BoundReport r = run_bound(f.design, f.cands, degree(n));
    ASSERT_NE(r.best(), nullptr) << n;
    for (const CandidateResult& c : f.design.candidates) {
      if (!c.feasible || reactive_elements(c.network) > n) continue;
      EXPECT_LE(r.best()->J, c.J * (1 + 1e-12)) << "degree " << n << " " << c.id;
    }
    EXPECT_LE(r.best()->peak_roll, r.theta_ref) << n;
    EXPECT_LE(r.storage_violation, 1e-12) << n;
    EXPECT_GE(r.min_real_part_ratio, -1e-9) << n;
    EXPECT_LE(static_cast<int>(r.poles.size()), n) << n;
    EXPECT_FALSE(r.network_id.empty()) << n;
    EXPECT_GE(r.headroom_pct, -1e-9) << n;  // the mapped start, to rounding
  }
}

TEST(PassiveBound, TheDegreeOneBoundIsMetByAOneReactiveElementNetwork) {
  // Over every passive Z of degree 1 (R, C, R | C, R + (R | C), ... and every other
  // positive-real first-order impedance) nothing beats N7 = R | C at its optimum by more than
  // the search's tolerance.
  const Fixture& f = fixture();
  const BoundReport r = run_bound(f.design, f.cands, degree(1));
  ASSERT_NE(r.best(), nullptr);
  EXPECT_EQ(r.network_id, "N7");
  EXPECT_TRUE(r.met) << r.headroom_pct;
  EXPECT_NEAR(r.best()->J, r.network_J, 5e-4 * r.network_J);
  EXPECT_EQ(r.poles.size(), 1u);
}

TEST(PassiveBound, TheDegreeOneSearchWithoutTheNetworksFindsN7sOptimumAndIsCertified) {
  // Independent start sets that never saw a network reach N7's J: the bound is found, not
  // inherited. Two seeds.
  for (const std::uint64_t seed : {5u, 9u}) {
    DesignReport design = fixture().design;
    design.options.seed = seed;
    const BoundReport r = run_bound(design, fixture().cands, degree(1, false));
    ASSERT_NE(r.best(), nullptr) << seed;
    EXPECT_EQ(r.network_id, "N7");
    EXPECT_NEAR(r.best()->J, r.network_J, 5e-4 * r.network_J) << "seed " << seed;
    EXPECT_TRUE(r.best()->certified) << "seed " << seed << " spread " << r.best()->spread_pct;
  }
}

TEST(BoundProblem, ItsGradientAgreesWithCentralDifferencesOfItsCost) {
  // At N17's optimum mapped into the 2-state family and at points near it.
  const Fixture& f = fixture();
  const CandidateResult* n17 = nullptr;
  for (const auto& c : f.design.candidates) {
    if (c.id == "N17") n17 = &c;
  }
  ASSERT_NE(n17, nullptr);
  const runtime::PassiveImpedanceFamily family(2, false, f.design.vehicle.R_a, 20.0);
  const auto u = family.parameters_of(storage_form(parse_sp_network(n17->network), n17->values));
  ASSERT_TRUE(u.has_value());
  const optimization::DesignEvaluator evaluator(f.design.vehicle, f.design.options.cost);
  BoundProblem problem(family, f.design, evaluator, f.design.benchmark.J,
                       f.design.theta_ref_deg * M_PI / 180.0);
  const unsigned seed = 41;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> x;
    for (const double ui : *u) x.push_back(carried(ui + (trial ? jitter(rng) : 0.0)));
    x.push_back(n17->values.at("C_A") * (1 + (trial ? jitter(rng) : 0.0)));
    const optimization::Evaluation e = problem.evaluate_with_gradient(x);
    ASSERT_TRUE(e.ok) << e.message;
    ASSERT_EQ(e.df_parts.size(), 2u);
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double h = 1e-6 * x[k];
      std::vector<double> xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      const optimization::Evaluation ep = problem.evaluate(xp), em = problem.evaluate(xm);
      ASSERT_TRUE(ep.ok && em.ok);
      const auto check = [&](double analytic, double plus, double minus, const char* what) {
        const double fd = (plus - minus) / (2 * h);
        EXPECT_NEAR(analytic * x[k], fd * x[k], 1e-5 + 1e-3 * std::abs(fd * x[k]))
            << what << " d/dx" << k << " trial " << trial << " seed " << seed;
      };
      check(e.df_parts[0][k], ep.f_parts[0], em.f_parts[0], "max F_R");
      check(e.df_parts[1][k], ep.f_parts[1], em.f_parts[1], "-min F_R");
      check(e.dg[k], ep.g, em.g, "max theta");
      check(e.dg_extra[0][k], ep.g_extra[0], em.g_extra[0], "-min theta");
    }
  }
}

TEST(PassiveBound, BadOptionsNameTheFieldAndTheRange) {
  BoundOptions o;
  o.degree = 5;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("degree"), std::string::npos) << e.what();
  }
  o = {};
  o.evaluations = 3;
  EXPECT_THROW(o.validate(), runtime::OptionError);
}

TEST(PassiveBound, ReactiveElementsCountsInertancesAndCompliances) {
  EXPECT_EQ(reactive_elements("R"), 0);
  EXPECT_EQ(reactive_elements("C | (R + I)"), 2);
  EXPECT_EQ(reactive_elements("I1 + (C1 | C2) + R"), 3);
}

}  // namespace
}  // namespace hisnet::study
