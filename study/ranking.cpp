// Ranking and ties of a finished study (docs/DESIGN.md, "Ranking and ties").
#include <algorithm>
#include <cmath>

#include "study/study_job.h"

namespace hisnet::study::detail {

namespace {

bool same_family(const CandidateResult& a, const CandidateResult& b) {
  return !a.family.empty() && a.family == b.family;
}

}  // namespace

void rank(DesignReport& report, double J_bench) {
  const double J_opt_bench =
      report.optimised_benchmark.feasible ? report.optimised_benchmark.J : J_bench;
  auto set_improvements = [&](CandidateResult& r) {
    r.improvement_vs_benchmark_pct = improvement_pct(J_bench, r.J);
    r.improvement_vs_optimised_benchmark_pct = improvement_pct(J_opt_bench, r.J);
  };
  set_improvements(report.benchmark);
  set_improvements(report.optimised_benchmark);
  for (auto& c : report.candidates) set_improvements(c);
  report.ranking.resize(report.candidates.size());
  for (std::size_t i = 0; i < report.ranking.size(); ++i) report.ranking[i] = i;
  auto good = [&](std::size_t i) {
    const CandidateResult& c = report.candidates[i];
    return c.feasible && usable_status(c.status) && std::isfinite(c.J);
  };
  std::stable_sort(report.ranking.begin(), report.ranking.end(), [&](std::size_t a, std::size_t b) {
    const bool ga = good(a), gb = good(b);
    if (ga != gb) return ga;
    const CandidateResult &ca = report.candidates[a], &cb = report.candidates[b];
    // A family's members realise its representative's optimum to rounding: the representative
    // ranks first, its members right after it.
    if (same_family(ca, cb) && ca.family_optimum != cb.family_optimum &&
        std::abs(ca.J - cb.J) <= 1e-6 * std::max(ca.J, cb.J)) {
      return cb.family_optimum;
    }
    if (ca.J != cb.J) return ca.J < cb.J;
    return a < b;
  });
  if (!report.ranking.empty() && good(report.ranking.front())) report.best = report.ranking[0];
  if (!report.best) return;
  const CandidateResult& b = report.candidates[*report.best];
  for (std::size_t k = 1; k < report.ranking.size(); ++k) {
    const std::size_t i = report.ranking[k];
    if (!good(i)) break;
    const CandidateResult& c = report.candidates[i];
    if (same_family(b, c)) continue;  // the same optimum, not a rival
    const double width = std::max({100.0 * report.options.tolerance, b.spread_pct, c.spread_pct});
    if (!(c.J - b.J <= 0.01 * width * b.J)) continue;
    report.tied_with_best.push_back(i);
  }
}

}  // namespace hisnet::study::detail
