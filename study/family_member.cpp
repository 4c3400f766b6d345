// Family members optimised once (docs/DESIGN.md, "Families"): a member realises its family's
// representative's optimum with its own values, checked by evaluating it there.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "runtime/numerics/number_format.h"
#include "runtime/optimization/family_realisation.h"
#include "study/config_hash.h"
#include "study/study_job.h"

namespace hisnet::study::detail {

using optimization::FamilyRealisation;
using optimization::PointCost;
using optimization::Variable;

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
}  // namespace

// A family member: its own values that realise the representative's optimum (same G(s)),
// checked by evaluating the member there. Empty when that fails (the member is then optimised
// on its own, from the best fit); `why` says why.
std::optional<CandidateResult> realise_family_member(const Job& job, const std::vector<Job>& jobs,
                                                     const StudyContext& ctx,
                                                     const std::string& hash,
                                                     std::vector<double>& best_fit,
                                                     std::string& why) {
  const runtime::VehicleParameters& vehicle = ctx.vehicle;
  const DesignOptions& options = ctx.options;
  const References& ref = ctx.ref;
  const auto t0 = std::chrono::steady_clock::now();
  const Job& rep = jobs[*job.family_source];
  const Job& source = realising_job(jobs, *job.family_source);
  const CandidateResult& target = *source.out;
  if (!target.feasible || !usable_status(target.status)) {
    why = "its family's representative " + rep.id + " has no feasible optimum; ";
    return std::nullopt;
  }
  const std::vector<Variable> vars = variables_of(job, ctx);
  std::vector<double> by_name;  // equally named parameters start at the target's values
  for (const Variable& v : vars) {
    const auto it = target.values.find(v.name);
    by_name.push_back(it == target.values.end() ? 0.0 : std::clamp(it->second, v.lower, v.upper));
  }
  const runtime::BranchOperator G = source.model->branch(bound_values(*source.model, target));
  const std::uint64_t seed = candidate_seed(options.seed, job.model->signature());
  const FamilyRealisation fit = optimization::realise_branch(*job.model, vars, G, {by_name}, seed);
  if (!fit.values.empty()) best_fit = fit.values;
  if (!fit.realised) {
    why = "no values inside its bounds realise its family's optimum (" + rep.id +
          ", closest G(s) " + runtime::format_number(fit.mismatch) + " relative); ";
    return std::nullopt;
  }
  runtime::ChannelWorkspace workspace;
  const PointCost c = optimization::evaluate_point(*job.model, vehicle, ctx.evaluator, fit.values,
                                                   workspace, options.max_pole_magnitude);
  if (!meets_constraints(c, ref) || !(std::abs(c.J - target.J) <= 1e-6 * target.J)) {
    why = "its values realising the optimum of " + rep.id + " evaluate to " +
          (c.ok ? "J = " + runtime::format_number(c.J) + " N, peak roll " +
                      runtime::format_number(c.peak_roll * kRadToDeg) + " deg" +
                      (c.full_car
                           ? ", peak pitch " + runtime::format_number(c.peak_pitch * kRadToDeg) +
                                 " deg, warp stiffness " + runtime::format_number(c.warp) + " N/m"
                           : std::string())
                : c.message) +
          "; ";
    return std::nullopt;
  }
  CandidateResult r = result_of(job);
  for (std::size_t i = 0; i < vars.size(); ++i) {
    r.values[vars[i].name] = fit.values[i];
    const double u =
        std::log(fit.values[i] / vars[i].lower) / std::log(vars[i].upper / vars[i].lower);
    if (u <= 1e-9) r.on_bound[vars[i].name] = "lower";
    if (u >= 1.0 - 1e-9) r.on_bound[vars[i].name] = "upper";
  }
  r.mechanical = mechanical_equivalents(vehicle, r.values);
  fill_point(r, c, ref);
  r.feasible = true;
  r.evaluations = 1;
  r.certified = target.certified;
  r.spread_pct = target.spread_pct;
  r.family_optimum = true;
  record_limits(r, job, jobs);
  adopt_better_limit(r, job, jobs, vehicle);
  r.status = "family_optimum";
  r.message = "realises the optimum of its family's representative " + rep.id +
              (&source != &rep ? " (at its limit " + source.id + ")" : std::string()) +
              ": the branch operators agree to " + runtime::format_number(fit.mismatch) +
              " relative at " + std::to_string(optimization::kFitFrequencies) +
              " frequencies; not optimised separately" +
              (r.at_limit ? "; the limit " + r.reduces_to + " is better still" : "");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.seed = seed;
  r.config_hash = hash;
  return r;
}

CandidateResult run_job(const Job& job, const std::vector<Job>& jobs, const StudyContext& ctx,
                        const std::string& hash) {
  if (!job.family_source) return optimise_job(job, jobs, ctx, hash);
  std::vector<double> fit;
  std::string why;
  if (auto r = realise_family_member(job, jobs, ctx, hash, fit, why)) {
    return std::move(*r);
  }
  std::vector<std::vector<double>> starts;
  if (!fit.empty()) starts.push_back(fit);
  return optimise_job(job, jobs, ctx, hash, starts, "optimised on its own: " + why);
}

}  // namespace hisnet::study::detail
