// The passive bound against the whole R=1,I=1,C=1 study (N1 .. N17): every candidate's optimum
// is >= the bound of its degree. At degree 1 the bound is searched *without* the networks as
// starts, so the comparison is not true by construction; at degree 2 the blind search is not
// reliable (one run stopped 0.27 % above N17: docs/BENCHMARKS.md), so it starts from every
// network mapped into the family, and the test checks that each of them is inside it and kept.
// Slow: the study and two bounds, about a minute on 2 cores.
#include "study/passive_bound.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hisnet::study {
namespace {

using runtime::NetworkModel;

TEST(PassiveBoundOverTheCaseStudy, EveryCandidatesOptimumIsAtLeastTheBoundOfItsDegree) {
  std::vector<DesignCandidate> cands;
  for (const NetworkModel& m : NetworkModel::builtin()) {
    if (m.id() != "benchmark") cands.push_back({m, "", "", {}});
  }
  ASSERT_EQ(cands.size(), 17u);
  DesignOptions o;
  o.threads = 2;
  o.seed = 1;
  const DesignReport design = run_design(NetworkModel::find_builtin("benchmark"), cands,
                                         runtime::VehicleParameters::defaults(), o);
  for (const int n : {1, 2}) {
    BoundOptions b;
    b.degree = n;
    b.warm_starts = n == 2;
    const BoundReport r = run_bound(design, cands, b);
    ASSERT_NE(r.best(), nullptr) << n;
    int compared = 0;
    for (const CandidateResult& c : design.candidates) {
      if (!c.feasible || reactive_elements(c.network) > n) continue;
      // Within the optimiser's tolerance (the certificate's 0.05 %): never below the bound.
      EXPECT_GE(c.J, r.best()->J * (1 - 5e-4)) << "degree " << n << " " << c.id << " " << c.network;
      ++compared;
    }
    EXPECT_GE(compared, n == 1 ? 6 : 14) << n;
    if (n == 1) {
      EXPECT_EQ(r.best()->start, "search");
    }
    EXPECT_LE(r.storage_violation, 1e-12) << n;
    EXPECT_GE(r.min_real_part_ratio, -1e-9) << n;
  }
}

}  // namespace
}  // namespace hisnet::study
