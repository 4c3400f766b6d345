// The study over the limit lattice (design.h LimitLink, enumeration/limit_lattice.h): simpler
// candidates first, warm starts from their optima, and no candidate worse than a limit.
#include <gtest/gtest.h>

#include <cmath>

#include "enumeration/catalogue.h"
#include "enumeration/limit_lattice.h"
#include "runtime/optimization/point_cost.h"
#include "study/design_study.h"
#include "tests/study/study_candidates.h"

namespace hisnet::study {
namespace {

using optimization::DesignEvaluator;
using optimization::PointCost;
using runtime::NetworkModel;
using runtime::VehicleParameters;

std::vector<DesignCandidate> standard_candidates_with_lattice() {
  return testing::standard_candidates(false);
}

DesignReport study(const DesignOptions& o) {
  return run_design(NetworkModel::find_builtin("benchmark"), standard_candidates_with_lattice(),
                    VehicleParameters::defaults(), o);
}

DesignReport small_study() {
  DesignOptions o;
  o.budget = 240;
  o.set_evaluations = 80;
  o.max_sets = 3;
  o.threads = 2;
  o.seed = 3;
  return study(o);
}

TEST(LimitLatticeStudy, NoCandidateIsWorseThanANetworkItContains) {
  const auto candidates = standard_candidates_with_lattice();
  const DesignReport r = small_study();
  int links = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    for (const LimitLink& l : candidates[i].limits) {
      const CandidateResult& c = r.candidates[i];
      const CandidateResult& limit = r.candidates[l.candidate];
      if (!limit.feasible) continue;
      ++links;
      ASSERT_TRUE(c.feasible) << c.id;
      EXPECT_LE(c.J, limit.J) << c.id << " " << c.network << " vs its limit " << limit.id << " "
                              << limit.network << " (" << l.element << ")";
    }
  }
  EXPECT_GT(links, 20);
}

TEST(LimitLatticeStudy, AnOptimumAtALimitIsThatLimitsOwnReproducibly) {
  const DesignReport r = small_study();
  const auto v = VehicleParameters::defaults();
  const runtime::CostOptions cost;
  const DesignEvaluator evaluator(v, cost);
  const auto candidates = standard_candidates_with_lattice();
  int at_limit = 0;
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const CandidateResult& c = r.candidates[i];
    EXPECT_EQ(c.limits.size() > 0, !candidates[i].limits.empty()) << c.id;
    if (!c.at_limit) continue;
    ++at_limit;
    const std::size_t k = realising_candidate(r, i);
    ASSERT_NE(k, i);
    EXPECT_FALSE(r.candidates[k].at_limit);
    EXPECT_EQ(c.J, r.candidates[k].J) << c.id;
    // The reported J is what the realising model gives at the reported values.
    runtime::ChannelWorkspace ws;
    const NetworkModel& m = candidates[k].model;
    const PointCost p = evaluate_point(m, v, evaluator, bound_values(m, r.candidates[k]), ws, 1e6);
    ASSERT_TRUE(p.ok) << p.message;
    EXPECT_NEAR(p.J, c.J, 1e-9 * c.J) << c.id;
  }
  SUCCEED() << at_limit << " candidates report a limit's optimum";
}

TEST(LimitLatticeStudy, ResultsDoNotDependOnTheThreadCount) {
  DesignOptions o;
  o.budget = 120;
  o.set_evaluations = 60;
  o.start_sets = 2;
  o.max_sets = 2;
  o.seed = 11;
  auto run = [&](int threads) {
    o.threads = threads;
    return study(o);
  };
  const DesignReport a = run(1), b = run(2);
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].J, b.candidates[i].J) << a.candidates[i].id;
    EXPECT_EQ(a.candidates[i].values, b.candidates[i].values) << a.candidates[i].id;
  }
}

}  // namespace
}  // namespace hisnet::study
