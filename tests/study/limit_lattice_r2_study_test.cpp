// Monotonicity over the limit lattice on R=2,I=1,C=1 (issue 10): 65 candidates compiled on
// demand (codegen::CompiledModels, the program's provider; the on-disk JIT cache makes a second
// run cheap), their families and their limit lattice as `hisnet design --elements R=2,I=1,C=1`
// builds them, and a reduced budget: the property holds by construction for any budget (a
// candidate reports a contained network's optimum when that is better than anything it found),
// so a short search tests exactly it. Label `slow` (minutes on a cold cache).
#include <gtest/gtest.h>

#include <cstdio>
#include <ios>
#include <vector>

#include "codegen/models/compiled_models.h"
#include "enumeration/catalogue.h"
#include "enumeration/limit_lattice.h"
#include "runtime/models/network_model.h"
#include "study/design_study.h"

namespace hisnet::study {
namespace {

std::vector<DesignCandidate> r2_candidates() {
  EnumerationOptions eo;
  eo.families = FamilyContext::SeriesCompliance;  // as cli/design_candidates.cpp
  const codegen::CompiledModels provider;         // the default (shared) JIT cache
  std::vector<DesignCandidate> out;
  std::vector<SpNetwork> nets;
  for (const auto& e : list_networks(Complexity{2, 1, 1}, eo)) {
    out.push_back({provider.model(e.network, e.id), e.id, e.family_id, {}});
    nets.push_back(e.network);
  }
  const auto lattice = limit_lattice(nets);
  for (std::size_t i = 0; i < nets.size(); ++i) {
    for (const auto& e : lattice[i]) {
      out[i].limits.push_back({e.target, e.element, e.to == ValueLimit::Infinity, e.names});
    }
  }
  return out;
}

// A family member reports its own evaluation at its fitted values, and a limit's optimum is
// evaluated with another model at equivalent values: the same J to rounding (measured: up to
// 3e-13 relative), not bit for bit.
constexpr double kEvaluationTolerance = 1e-9;

TEST(LimitLatticeStudyR2, NoCandidateIsWorseThanANetworkItContains) {
  const std::vector<DesignCandidate> candidates = r2_candidates();
  ASSERT_EQ(candidates.size(), 65u);
  DesignOptions o;
  o.budget = 240;
  o.set_evaluations = 80;
  o.max_sets = 3;
  o.threads = 2;
  o.seed = 5;
  const DesignReport r = run_design(runtime::NetworkModel::find_builtin("benchmark"), candidates,
                                    runtime::VehicleParameters::defaults(), o);
  ASSERT_EQ(r.candidates.size(), candidates.size());
  int links = 0, at_limit = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const CandidateResult& c = r.candidates[i];
    at_limit += c.at_limit ? 1 : 0;
    for (const LimitLink& l : candidates[i].limits) {
      const CandidateResult& limit = r.candidates[l.candidate];
      if (!limit.feasible) continue;
      ++links;
      ASSERT_TRUE(c.feasible) << c.id << " " << c.network << " (its limit " << limit.id << " is)";
      EXPECT_LE(c.J, limit.J * (1.0 + kEvaluationTolerance))
          << std::scientific << (c.J - limit.J) / limit.J << " relative, " << c.status << ": "
          << c.id << " " << c.network << " vs its limit " << limit.id << " " << limit.network << " ("
          << l.element << ")";
    }
  }
  std::printf("%d limit links checked, %d candidates report a limit's optimum, %.1f s\n", links,
              at_limit, r.seconds);
  EXPECT_GT(links, 100);
}

}  // namespace
}  // namespace hisnet::study
