// The certified search (certified_search.h): independent start sets, the certificate, the warm
// set, the epigraph form of a minimax objective, and its option errors.
#include "runtime/optimization/certified_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "runtime/errors.h"

namespace hisnet::optimization {
namespace {

// A multimodal function of two positive values in log space (offset by 1: the agreement is
// relative in f): the global minimum 1 at
// x = (1e2, 1e-2), a basin 0.2 higher at (1e-2, 1e2), ripples everywhere.
Evaluation bumpy(std::span<const double> x) {
  const double a = std::log10(x[0]), b = std::log10(x[1]);
  const double g = std::pow(a - 2, 2) + std::pow(b + 2, 2);
  const double l = 0.2 + std::pow(a + 2, 2) + std::pow(b - 2, 2);
  const double ripple = 0.01 * (1 - std::cos(2 * std::numbers::pi * a)) * (1 + b * b) * 1e-2;
  return {1.0 + std::min(g, l) + ripple, -1.0};  // no binding constraint
}

std::vector<Variable> box() { return {{"x", 1e-4, 1e4, 0.0}, {"y", 1e-4, 1e4, 0.0}}; }

CertifiedSearchOptions options(std::uint64_t seed) {
  CertifiedSearchOptions o;
  o.seed = seed;
  o.set_evaluations = 400;
  o.max_evaluations = 8000;
  o.set.global = GlobalAlgorithm::kLatinHypercube;
  o.set.global_fraction = 0.5;
  o.set.local_starts = 3;
  o.tolerance = 1e-3;
  return o;
}

TEST(CertifiedSearch, IndependentSetsAgreeOnTheGlobalMinimum) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const CertifiedSearchResult r = certified_search(box(), bumpy, options(seed));
    ASSERT_TRUE(r.best.usable()) << "seed " << seed << ": " << r.message;
    EXPECT_TRUE(r.certified) << "seed " << seed << ": " << r.message;
    EXPECT_GE(r.agreeing_sets, 3) << "seed " << seed;
    EXPECT_NEAR(r.best.x[0], 1e2, 0.1) << "seed " << seed;
    EXPECT_NEAR(r.best.f, 1.0, 1e-6) << "seed " << seed;
    EXPECT_LE(r.evaluations, 8000) << "seed " << seed;
  }
}

TEST(CertifiedSearch, IsDeterministicForASeed) {
  const CertifiedSearchResult a = certified_search(box(), bumpy, options(5));
  const CertifiedSearchResult b = certified_search(box(), bumpy, options(5));
  EXPECT_EQ(a.best.x, b.best.x);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(CertifiedSearch, WarmSetIsRunFirstButNeverCertifies) {
  CertifiedSearchOptions o = options(1);
  o.start_sets = 1;
  o.max_sets = 1;
  o.set_evaluations = 40;  // too few for the independent set to find the minimum reliably
  o.max_evaluations = 80;
  o.warm_starts = {{1e2, 1e-2}};  // the minimum itself
  const CertifiedSearchResult r = certified_search(box(), bumpy, o);
  ASSERT_FALSE(r.sets.empty());
  EXPECT_TRUE(r.sets.front().warm);
  EXPECT_NEAR(r.best.f, 1.0, 1e-9);
  // Only independent sets count: the warm set's optimum alone certifies nothing.
  int independent_at_best = 0;
  for (const auto& s : r.sets) {
    if (!s.warm && s.f <= 1.0 + 1e-3) ++independent_at_best;
  }
  EXPECT_EQ(r.certified, independent_at_best >= 1);
}

TEST(CertifiedSearch, UncertifiedWhenTheSetsDisagree) {
  // Each set sees the function shifted up by 1 % more than the last (a stand-in for sets that
  // land in different basins): their bests cannot agree within 0.05 %.
  int calls = 0;
  auto drifting = [&](std::span<const double> x) {
    const double set = static_cast<double>(calls++ / 40);
    return Evaluation{1.0 + 0.01 * set + 1e-6 * std::abs(std::log10(x[0])), -1.0};
  };
  CertifiedSearchOptions o = options(3);
  o.set_evaluations = 40;
  o.max_evaluations = 120;
  o.max_sets = 3;
  o.zoom_rounds = 0;
  const CertifiedSearchResult r = certified_search(box(), drifting, o);
  EXPECT_FALSE(r.certified);
  EXPECT_EQ(r.agreeing_sets, 1);
  EXPECT_GT(r.spread_pct, 1.0);
  EXPECT_NE(r.message.find("not certified"), std::string::npos) << r.message;
  EXPECT_EQ(r.sets.size(), 3u);
}

TEST(CertifiedSearch, EpigraphLocalSearchSolvesAMinimaxExactly) {
  // min max(f1, f2) with f1 = (a-1)^2 + b^2 + 1 + a, f2 = (a+1)^2 + b^2 + 1 - a: the minimum
  // sits on the crease f1 = f2 (a = 0), where plain COBYLA on the max stalls.
  auto parts = [](std::span<const double> x) {
    const double a = std::log10(x[0]), b = std::log10(x[1]);
    Evaluation e;
    e.f_parts = {(a - 1) * (a - 1) + b * b + 1 + a, (a + 1) * (a + 1) + b * b + 1 - a};
    e.g = -1.0;
    return e;
  };
  CertifiedSearchOptions o = options(2);
  o.set.objective_parts = 2;
  const CertifiedSearchResult r = certified_search(box(), parts, o);
  ASSERT_TRUE(r.best.usable()) << r.message;
  EXPECT_NEAR(r.best.f, 2.0, 1e-7);  // at a = 0, b = 0: f1 = f2 = 2
  EXPECT_NEAR(std::log10(r.best.x[0]), 0.0, 1e-4);
}

TEST(CertifiedSearch, OptimaAtALimitAreSnappedOntoTheBound) {
  // J decreases very slowly as x -> 0 (an element going to its limit): every set ends on the
  // lower bound exactly, so the sets agree even at a tight tolerance.
  auto flat = [](std::span<const double> x) {
    const double a = std::log10(x[0]), b = std::log10(x[1]);
    return Evaluation{1.0 + 1e-5 * (a + 4.0) + (b - 1.0) * (b - 1.0), -1.0};
  };
  CertifiedSearchOptions o = options(4);
  o.tolerance = 1e-7;
  const CertifiedSearchResult r = certified_search(box(), flat, o);
  ASSERT_TRUE(r.best.usable()) << r.message;
  EXPECT_EQ(r.best.x[0], 1e-4);
  EXPECT_EQ(r.best.on_bound[0], BoundHit::kLower);
  EXPECT_TRUE(r.certified) << r.message;
}

TEST(CertifiedSearch, TheGradientPolishEndsEverySetOnTheExactOptimum) {
  // min 3 + a + b s.t. a^2 + b^2 <= 1 (a, b = log10 x, y): a curved active constraint, where a
  // short derivative-free set stops short; a polish with exact gradients ends every set at
  // a = b = -1/sqrt(2), f = 3 - sqrt(2).
  auto value = [](std::span<const double> x, bool gradient) {
    const double a = std::log10(x[0]), b = std::log10(x[1]);
    Evaluation e{3.0 + a + b, a * a + b * b - 1.0};
    if (gradient) {  // d/dx = d/da / (x ln 10)
      const double ka = 1.0 / (x[0] * std::log(10.0)), kb = 1.0 / (x[1] * std::log(10.0));
      e.df = {ka, kb};
      e.dg = {2 * a * ka, 2 * b * kb};
    }
    return e;
  };
  const double optimum = 3.0 - std::sqrt(2.0);
  CertifiedSearchOptions o = options(2);
  o.set_evaluations = 120;
  o.zoom_rounds = 0;
  o.tolerance = 1e-9;
  const EvaluationFunction plain = [&](std::span<const double> x) { return value(x, false); };
  const CertifiedSearchResult without = certified_search(box(), plain, o);
  o.polish_evaluations = 30;
  o.set.evaluate_with_gradient = [&](std::span<const double> x) { return value(x, true); };
  const CertifiedSearchResult with = certified_search(box(), plain, o);
  ASSERT_TRUE(with.best.usable()) << with.message;
  // To the gradient stages' constraint margin (1e-9 inside the constraint).
  EXPECT_NEAR(with.best.f, optimum, 2e-9);
  EXPECT_GE(with.best.f, optimum);  // feasible
  EXPECT_TRUE(with.certified) << with.message;
  for (const StartSetOutcome& set : with.sets) EXPECT_NEAR(set.f, optimum, 2e-9);
  double worst = 0.0;  // the test needs sets that stop short without the polish
  for (const StartSetOutcome& set : without.sets) worst = std::max(worst, set.f - optimum);
  EXPECT_GT(worst, 1e-8);
}

TEST(CertifiedSearch, BadOptionsAreErrorsNamingTheOption) {
  auto expect_error = [](CertifiedSearchOptions o, const std::string& what) {
    try {
      certified_search(box(), bumpy, o);
      ADD_FAILURE() << "no error for " << what;
    } catch (const runtime::OptionError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  CertifiedSearchOptions o = options(1);
  o.tolerance = 0.0;
  expect_error(o, "certificate tolerance");
  o = options(1);
  o.tolerance = std::nan("");
  expect_error(o, "certificate tolerance");
  o = options(1);
  o.start_sets = 0;
  expect_error(o, "start sets");
  o = options(1);
  o.polish_evaluations = -1;
  expect_error(o, "gradient polish");
  o = options(1);
  o.max_sets = 1;
  expect_error(o, "max sets");
  o = options(1);
  o.max_evaluations = 100;  // below one set
  expect_error(o, "evaluation cap");
}

}  // namespace
}  // namespace hisnet::optimization
