// A family is optimised once (docs/DESIGN.md, "Families"): members realise their
// representative's optimum with their own values (family_realisation.h), verified by evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "enumeration/catalogue.h"
#include "enumeration/limit_lattice.h"
#include "runtime/optimization/family_realisation.h"
#include "runtime/optimization/point_cost.h"
#include "study/design_study.h"
#include "tests/study/study_candidates.h"

namespace hisnet::study {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;
using namespace optimization;  // the family fit (family_realisation.h) is tested here with the study

std::vector<Variable> default_variables(const NetworkModel& m) {
  std::vector<Variable> vars;
  const DesignBounds bounds;
  for (const auto& p : m.parameters()) {
    const ValueBounds b = bounds.for_parameter(p);
    vars.push_back({p, b.lower, b.upper, 0.0});
  }
  return vars;
}

TEST(FamilyRealisation, ASeriesComplianceMemberRealisesItsRepresentativesBranch) {
  // N6 = R + C in series with C_A is N1 = R with 1/C_A' = 1/C + 1/C_A.
  const NetworkModel rep = NetworkModel::find_builtin("N1");
  const NetworkModel member = NetworkModel::find_builtin("N6");
  const double R = 3.1e8, C_A = 4.0e-10;
  const runtime::BranchOperator target = rep.branch({R, C_A});
  const FamilyRealisation fit = realise_branch(member, default_variables(member), target, {}, 7);
  ASSERT_TRUE(fit.realised) << "mismatch " << fit.mismatch;
  ASSERT_EQ(fit.values.size(), 3u);  // R, C, C_A
  EXPECT_NEAR(fit.values[0], R, 1e-7 * R);
  EXPECT_NEAR(1.0 / fit.values[1] + 1.0 / fit.values[2], 1.0 / C_A, 1e-7 / C_A);
  EXPECT_LE(branch_mismatch(member.branch(fit.values), target), kRealisedMismatch);
}

TEST(FamilyRealisation, ANetworkOfAnotherFamilyDoesNotRealiseTheBranch) {
  // N15 = R | (I + C) and N13 = I + (R | C): different supports of P and Q.
  const NetworkModel a = NetworkModel::find_builtin("N15");
  const NetworkModel b = NetworkModel::find_builtin("N13");
  const runtime::BranchOperator target = a.branch({7.45e8, 6.79e5, 4.12e-10, 1.6e-9});
  const FamilyRealisation fit = realise_branch(b, default_variables(b), target, {}, 3);
  EXPECT_FALSE(fit.realised);
  EXPECT_GT(fit.mismatch, 1e-4);
}

TEST(FamilyRealisation, AMemberThatCannotReachTheOptimumIsNotRealised) {
  // N3 = C has no s term in G: it cannot realise R s + 1/C_A with R > 0.
  const NetworkModel rep = NetworkModel::find_builtin("N1");
  const NetworkModel member = NetworkModel::find_builtin("N3");
  const runtime::BranchOperator target = rep.branch({1e5, 2.2e-10});
  const FamilyRealisation fit = realise_branch(member, default_variables(member), target, {}, 1);
  EXPECT_FALSE(fit.realised);
  EXPECT_GT(fit.mismatch, kRealisedMismatch);
  EXPECT_GT(fit.evaluations, 0);
}

TEST(FamilyRealisation, BranchMismatchIsRoundingForOneFunctionAndLargeForAnother) {
  const NetworkModel m = NetworkModel::find_builtin("N17");
  const runtime::BranchOperator g = m.branch({6.2e8, 9e7, 5e-10, 1.5e-9});
  EXPECT_LE(branch_mismatch(g, g), 1e-15);
  runtime::BranchOperator scaled = g;  // P/Q with a common factor: the same function
  for (double& c : scaled.P) c *= 3.0;
  for (double& c : scaled.Q) c *= 3.0;
  EXPECT_LE(branch_mismatch(scaled, g), 1e-14);
  EXPECT_GT(branch_mismatch(m.branch({6.2e8, 9e7, 5e-10, 1.6e-9}), g), 1e-3);
}

TEST(FamilyDistinction, SupportAndDimensionOfSimpleBranches) {
  const BranchStructure r = branch_structure(NetworkModel::find_builtin("N1"));  // R s + 1/C_A
  EXPECT_EQ(r.support_P, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.support_Q, (std::vector<int>{0}));
  EXPECT_EQ(r.dimension, 2);
  const BranchStructure n17 = branch_structure(NetworkModel::find_builtin("N17"));
  EXPECT_EQ(n17.dimension, 4);
  EXPECT_EQ(distinguish(r, n17), FamilyDistinction::kDifferentSupport);
}

TEST(FamilyDistinction, MembersOfOneFamilyAreNeverSeparated) {
  // A proof of difference between two members of one family would be a false proof.
  EnumerationOptions eo;
  eo.families = FamilyContext::SeriesCompliance;
  const auto list = list_networks(Complexity{1, 1, 1}, eo);
  int same = 0, separated = 0;
  for (std::size_t a = 0; a < list.size(); ++a) {
    for (std::size_t b = a + 1; b < list.size(); ++b) {
      const auto sa = branch_structure(NetworkModel::find_builtin(list[a].id));
      const auto sb = branch_structure(NetworkModel::find_builtin(list[b].id));
      const FamilyDistinction d = distinguish(sa, sb);
      if (list[a].family_id == list[b].family_id && !list[a].family_by_limit &&
          !list[b].family_by_limit) {
        ++same;
        EXPECT_EQ(d, FamilyDistinction::kUndecided) << list[a].id << " " << list[b].id;
      } else if (d != FamilyDistinction::kUndecided) {
        ++separated;
      }
    }
  }
  EXPECT_EQ(same, 4);  // N1~N6, N2~N8, N4~N10, N5~N14
  EXPECT_GT(separated, 50);
}

std::vector<DesignCandidate> standard_candidates_with_families() {
  return testing::standard_candidates(true);
}

DesignReport small_family_study() {
  DesignOptions o;
  o.budget = 240;
  o.set_evaluations = 80;
  o.max_sets = 3;
  o.threads = 2;
  o.seed = 3;
  return run_design(NetworkModel::find_builtin("benchmark"), standard_candidates_with_families(),
                    VehicleParameters::defaults(), o);
}

const CandidateResult& by_id(const DesignReport& r, const std::string& id) {
  const auto it = std::find_if(r.candidates.begin(), r.candidates.end(),
                               [&](const CandidateResult& c) { return c.id == id; });
  EXPECT_NE(it, r.candidates.end()) << id;
  return *it;
}

TEST(FamilyStudy, MembersRealiseTheirRepresentativesOptimumWithoutASearch) {
  const DesignReport r = small_family_study();
  const auto v = VehicleParameters::defaults();
  const DesignEvaluator evaluator(v, runtime::CostOptions{});
  const auto candidates = standard_candidates_with_families();
  int members = 0;
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const CandidateResult& c = r.candidates[i];
    if (!c.family_optimum) continue;
    ++members;
    EXPECT_EQ(c.status, "family_optimum");
    EXPECT_EQ(c.evaluations, 1) << c.id;
    const CandidateResult& rep = by_id(r, c.family);
    EXPECT_FALSE(rep.family_optimum);
    EXPECT_EQ(c.certified, rep.certified);
    if (!c.at_limit) {
      EXPECT_NEAR(c.J, rep.J, 1e-6 * rep.J) << c.id << " vs " << rep.id;
      // The reported J is the member's own model at the reported values.
      runtime::ChannelWorkspace ws;
      const NetworkModel& m = candidates[i].model;
      const PointCost p = evaluate_point(m, v, evaluator, bound_values(m, c), ws, 1e6);
      ASSERT_TRUE(p.ok) << p.message;
      EXPECT_DOUBLE_EQ(p.J, c.J) << c.id;
      // Ranked right after its representative, never before it.
      const auto pos = [&](const std::string& id) {
        return std::find_if(r.ranking.begin(), r.ranking.end(),
                            [&](std::size_t k) { return r.candidates[k].id == id; }) -
               r.ranking.begin();
      };
      EXPECT_GT(pos(c.id), pos(rep.id)) << c.id;
    }
    if (r.best && r.candidates[*r.best].family == c.family) {  // the same optimum, not a rival
      EXPECT_EQ(std::count(r.tied_with_best.begin(), r.tied_with_best.end(), i), 0) << c.id;
    }
  }
  EXPECT_GE(members, 2) << "N6 and N8 realise N1's and N2's optima";
  // 12 families. Two pairs share support and dimension (4 parameters each in a 5-dimensional
  // space of G(s) up to scale): N11 = R | I | C and N17 = C | (R + I), N15 = R | (I + C) and
  // N16 = I | (R + C). They differ (e.g. G - 1/C_A ~ s^2 vs ~ s at s -> 0 for the first pair),
  // but neither test proves it, so they are reported undecided; the other 64 are proven.
  const FamilySeparation& f = r.family_separation;
  EXPECT_EQ(f.families.size(), 12u);
  EXPECT_EQ(f.pairs(), 66);
  EXPECT_EQ(f.different_support + f.different_dimension, 64);
  using Pair = std::pair<std::string, std::string>;
  EXPECT_EQ(f.undecided, (std::vector<Pair>{{"N11", "N17"}, {"N15", "N16"}}));
}

TEST(FamilyStudy, AMemberThatCannotRealiseItsFamilysOptimumIsOptimisedOnItsOwn) {
  const DesignReport r = small_family_study();
  const CandidateResult& n1 = by_id(r, "N1");
  const CandidateResult& n3 = by_id(r, "N3");  // C: no s term, while N1's optimum has R > 0
  ASSERT_EQ(n3.family, "N1");
  ASSERT_TRUE(n1.feasible);
  EXPECT_GT(n1.values.at("R"), 0.0);
  EXPECT_FALSE(n3.family_optimum);
  EXPECT_GT(n3.evaluations, 1);
  EXPECT_NE(n3.message.find("optimised on its own"), std::string::npos) << n3.message;
}

TEST(FamilyStudy, NoCandidateIsWorseThanANetworkItContains) {
  const auto candidates = standard_candidates_with_families();
  const DesignReport r = small_family_study();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    for (const LimitLink& l : candidates[i].limits) {
      const CandidateResult& limit = r.candidates[l.candidate];
      if (!limit.feasible) continue;
      EXPECT_LE(r.candidates[i].J, limit.J * (1 + 1e-9))
          << r.candidates[i].id << " vs " << limit.id;
    }
  }
}

}  // namespace
}  // namespace hisnet::study
