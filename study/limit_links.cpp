// The limit lattice inside the study (docs/DESIGN.md, "Limit lattice"): a candidate starts from
// the optima of the simpler candidates it contains, and never reports a worse J than theirs.
#include <algorithm>
#include <limits>

#include "study/study_job.h"

namespace hisnet::study::detail {

using optimization::BoundHit;
using optimization::Variable;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// The optimum of each simpler candidate mapped into this one's variables: its values by the
// name map, the vanishing element at its bound.
std::vector<std::vector<double>> warm_starts(const Job& job, const std::vector<Job>& jobs,
                                             const std::vector<Variable>& vars) {
  std::vector<std::vector<double>> out;
  for (const LimitLink& link : job.limits) {
    const CandidateResult& from = *jobs[link.candidate].out;
    if (!from.feasible) continue;
    std::vector<double> x;
    for (const Variable& v : vars) {
      if (v.name == link.element) {
        x.push_back(link.to_upper ? v.upper : v.lower);
        continue;
      }
      const auto n = link.names.find(v.name);
      const std::string& source = n == link.names.end() ? v.name : n->second;
      const auto value = from.values.find(source);
      x.push_back(value == from.values.end() ? 0.0 : value->second);  // 0: mid-point
    }
    out.push_back(std::move(x));
  }
  return out;
}

// A candidate contains each of its limits exactly (the vanishing element at 0 or inf), which the
// bounds only approach: when a limit's optimum is better than the search's, that limit is the
// candidate's optimum (docs/DESIGN.md, "Limit lattice"), so no candidate reports a worse J
// than a network it contains.
void adopt_better_limit(CandidateResult& r, const Job& job, const std::vector<Job>& jobs,
                        const runtime::VehicleParameters& vehicle) {
  const LimitLink* best = nullptr;
  for (const LimitLink& link : job.limits) {
    const CandidateResult& from = *jobs[link.candidate].out;
    if (!from.feasible || !usable_status(from.status)) continue;
    const double J = best ? jobs[best->candidate].out->J : (r.feasible ? r.J : kInf);
    if (from.J < J * (1.0 - 1e-12)) best = &link;
  }
  if (!best) return;
  const CandidateResult& from = *jobs[best->candidate].out;
  r.J = from.J;
  r.peak_roll_deg = from.peak_roll_deg;
  r.full_car = from.full_car;
  r.constraint_margin_deg = from.constraint_margin_deg;
  r.constraint_margin_pct = from.constraint_margin_pct;
  r.feasible = true;
  r.on_bound.clear();
  for (const auto& p : r.parameters) {
    if (p == best->element) {
      r.values[p] = best->to_upper ? kInf : 0.0;
      r.on_bound[p] = best->to_upper ? "infinity" : "zero";
      continue;
    }
    const auto n = best->names.find(p);
    if (n == best->names.end() && p != "C_A") {
      // Gone with the vanishing element (e.g. I when R -> inf opens R + I): any value.
      r.values.erase(p);
      r.on_bound[p] = "irrelevant";
      continue;
    }
    const std::string& source = n == best->names.end() ? p : n->second;
    r.values[p] = from.values.at(source);
    if (auto b = from.on_bound.find(source); b != from.on_bound.end()) r.on_bound[p] = b->second;
  }
  r.mechanical = mechanical_equivalents(vehicle, r.values, *job.model);
  r.reduces_to = jobs[best->candidate].id;
  r.at_limit = true;
}

// The limits' ids, and the one an element on a bound leaves (reduces_to).
void record_limits(CandidateResult& r, const Job& job, const std::vector<Job>& jobs) {
  for (const LimitLink& link : job.limits) {
    const std::string& id = jobs[link.candidate].id;
    if (std::find(r.limits.begin(), r.limits.end(), id) == r.limits.end()) r.limits.push_back(id);
    const auto hit = r.on_bound.find(link.element);
    if (r.reduces_to.empty() && hit != r.on_bound.end() &&
        (hit->second == "upper") == link.to_upper) {
      r.reduces_to = id;
    }
  }
}

// The job whose model and result realise job k's optimum: k, or the limit it is at (followed).
const Job& realising_job(const std::vector<Job>& jobs, std::size_t k) {
  const Job* j = &jobs[k];
  for (std::size_t guard = 0; j->out->at_limit && guard < jobs.size(); ++guard) {
    const auto next = std::find_if(jobs.begin(), jobs.end(),
                                   [&](const Job& x) { return x.id == j->out->reduces_to; });
    if (next == jobs.end()) break;
    j = &*next;
  }
  return *j;
}

}  // namespace hisnet::study::detail
