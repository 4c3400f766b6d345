// One candidate of the study optimised by the certified search (docs/DESIGN.md, "The problem
// for one candidate", "Certified search"): its variables, the scaled cost and constraints with
// their exact gradients, the search's settings, and the result from one more evaluation.
#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/optimization/certified_search.h"
#include "study/config_hash.h"
#include "study/design_problem.h"
#include "study/study_job.h"

namespace hisnet::study::detail {

using optimization::BoundHit;
using optimization::CertifiedSearchOptions;
using optimization::CertifiedSearchResult;
using optimization::evaluate_point;
using optimization::evaluate_point_with_gradient;
using optimization::Evaluation;
using optimization::EvaluationFunction;
using optimization::LocalAlgorithm;
using optimization::OptimizeResult;
using optimization::PointCost;
using optimization::PointCostGradient;
using optimization::StartSetOutcome;
using optimization::Variable;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kInf = std::numeric_limits<double>::infinity();

CertifiedSearchOptions search_options(const DesignOptions& options, std::size_t n,
                                      std::uint64_t seed) {
  CertifiedSearchOptions c;
  c.start_sets = options.start_sets;
  c.tolerance = options.tolerance;
  c.max_sets = options.max_sets;
  c.set_evaluations =
      std::min(options.budget,
               options.set_evaluations > 0 ? options.set_evaluations : default_set_evaluations(n));
  c.max_evaluations = options.budget;
  c.seed = seed;
  c.set = options.optimizer;
  return c;
}

}  // namespace

bool meets_constraints(const PointCost& c, const References& ref) {
  if (!c.ok || !(c.peak_roll <= ref.theta)) return false;
  return !c.full_car || (c.peak_pitch <= ref.full_car.pitch && c.warp <= ref.full_car.warp);
}

void fill_point(CandidateResult& r, const PointCost& c, const References& ref) {
  r.J = c.ok ? c.J : kInf;
  r.peak_roll_deg = c.ok ? c.peak_roll * kRadToDeg : kInf;
  r.constraint_margin_deg = c.ok ? (ref.theta - c.peak_roll) * kRadToDeg : -kInf;
  r.constraint_margin_pct = c.ok ? 100.0 * (ref.theta - c.peak_roll) / ref.theta : -kInf;
  if (c.full_car) {
    r.full_car = FullCarFigures{c.ok ? c.peak_pitch * kRadToDeg : kInf, c.ok ? c.warp : kInf};
  }
}

CandidateResult result_of(const Job& job) {
  CandidateResult r;
  r.id = job.id;
  r.network = job.model->expr();
  r.role = job.role;
  r.family = job.family;
  r.parameters = job.model->parameters();
  return r;
}

std::vector<Variable> variables_of(const Job& job, const StudyContext& ctx) {
  const DesignBounds bounds = job.role == "optimised_benchmark" && !ctx.options.bound_benchmark
                                  ? DesignBounds{}
                                  : ctx.options.bounds;
  std::vector<Variable> vars;
  for (const auto& p : job.model->parameters()) {
    const ValueBounds b = bounds.for_parameter(p);
    Variable v{p, b.lower, b.upper, 0.0};
    const ParameterKind kind = parameter_kind(p);
    const double start = kind == ParameterKind::kAccumulator  ? ctx.vehicle.C_A
                         : kind == ParameterKind::kResistance ? ctx.vehicle.R_a
                                                              : 0.0;
    if (start > 0) v.initial = std::clamp(start, b.lower, b.upper);
    vars.push_back(v);
  }
  return vars;
}

namespace {

// The search's best point as the candidate's result: values, bounds hit, and the numbers of one
// more evaluation of that point in SI units.
CandidateResult result_of_search(const Job& job, const std::vector<Job>& jobs,
                                 const StudyContext& ctx, DesignProblem& problem,
                                 const CertifiedSearchResult& search) {
  const OptimizeResult& res = search.best;
  const std::vector<Variable>& vars = problem.variables();
  CandidateResult r = result_of(job);
  for (std::size_t i = 0; i < vars.size(); ++i) {
    r.values[vars[i].name] = res.x[i];
    if (res.on_bound[i] != BoundHit::kNone) r.on_bound[vars[i].name] = to_string(res.on_bound[i]);
  }
  r.mechanical = mechanical_equivalents(ctx.vehicle, r.values, *job.model);
  const PointCost c = problem.cost(res.x);
  fill_point(r, c, ctx.ref);
  r.feasible = res.usable() && meets_constraints(c, ctx.ref);
  r.evaluations = search.evaluations;
  r.certified = search.certified;
  r.spread_pct = search.spread_pct;
  r.starts = static_cast<int>(search.sets.size());
  for (const StartSetOutcome& set : search.sets) r.start_set_J.push_back(set.f * ctx.ref.J);
  r.warm_set = !search.sets.empty() && search.sets.front().warm;
  record_limits(r, job, jobs);
  adopt_better_limit(r, job, jobs, ctx.vehicle);
  r.status = to_string(res.status);
  r.seconds = search.seconds;
  return r;
}

}  // namespace

CandidateResult optimise_job(const Job& job, const std::vector<Job>& jobs, const StudyContext& ctx,
                             const std::string& hash,
                             const std::vector<std::vector<double>>& extra_starts,
                             const std::string& note) {
  DesignProblem problem(*job.model, variables_of(job, ctx), ctx.vehicle, ctx.options, ctx.evaluator,
                        ctx.ref.J, ctx.ref.theta, ctx.ref.full_car);
  const std::uint64_t seed = candidate_seed(ctx.options.seed, job.model->signature());
  CertifiedSearchOptions so = search_options(ctx.options, problem.variables().size(), seed);
  so.set.extra_constraints = problem.extra_constraints();
  std::string note_gradient;
  if (problem.has_gradient()) {
    so.set.evaluate_with_gradient = [&](std::span<const double> x) {
      return problem.evaluate_with_gradient(x);
    };
    so.polish_evaluations = ctx.options.gradient_polish;
  } else if (so.set.local == LocalAlgorithm::kSlsqp || so.set.local == LocalAlgorithm::kCcsaq) {
    so.set.local = LocalAlgorithm::kCobyla;
    note_gradient = ctx.evaluator.full_car() != nullptr
                        ? "no exact gradients on the full car: LN_COBYLA used; "
                        : "no gradients for this model (no branch Jacobian): LN_COBYLA used; ";
  }
  so.set.objective_parts = problem.objective_parts();
  so.warm_starts = warm_starts(job, jobs, problem.variables());
  so.warm_starts.insert(so.warm_starts.end(), extra_starts.begin(), extra_starts.end());
  const CertifiedSearchResult search = optimization::certified_search(
      problem.variables(), [&](std::span<const double> x) { return problem.evaluate(x); }, so);

  CandidateResult r = result_of_search(job, jobs, ctx, problem, search);
  r.message = note + note_gradient + search.message + "; best set: " + search.best.message +
              (r.at_limit ? "; the limit " + r.reduces_to +
                                " is better than any point inside the "
                                "bounds: reported as this candidate's optimum"
                          : "");
  r.seed = seed;
  r.config_hash = hash;
  return r;
}

}  // namespace hisnet::study::detail
