// The study driver of design.h: the benchmark as reference, the optimised benchmark and every
// candidate optimised by the certified search (certified_search.h), simpler candidates first
// (the limit lattice), each candidate warm-started from the optima of the candidates it
// contains. docs/DESIGN.md explains the choices.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "runtime/errors.h"
#include "runtime/number_format.h"
#include "runtime/optimization/dependency_pool.h"
#include "runtime/optimization/design.h"
#include "runtime/optimization/family_realisation.h"

namespace hisnet::optimization {

using runtime::ModelError;
using runtime::OptionError;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Job {
  const runtime::NetworkModel* model;
  std::string role;
  std::string id;
  std::string family;
  CandidateResult* out;
  std::vector<LimitLink> limits;  // candidate indices shifted to job indices
  /// The job of this candidate's family representative (another member of its family), whose
  /// optimum this one realises instead of being optimised (docs/DESIGN.md, "Families").
  std::optional<std::size_t> family_source;
};

struct References {
  double J = 0.0;
  double theta = 0.0;  // rad
};

void fill_point(CandidateResult& r, const PointCost& c, const References& ref) {
  r.J = c.ok ? c.J : kInf;
  r.peak_roll_deg = c.ok ? c.peak_roll * kRadToDeg : kInf;
  r.constraint_margin_deg = c.ok ? (ref.theta - c.peak_roll) * kRadToDeg : -kInf;
  r.constraint_margin_pct = c.ok ? 100.0 * (ref.theta - c.peak_roll) / ref.theta : -kInf;
}

std::vector<Variable> variables_of(const Job& job, const runtime::VehicleParameters& vehicle,
                                   const DesignOptions& options) {
  const DesignBounds bounds = job.role == "optimised_benchmark" && !options.bound_benchmark
                                  ? DesignBounds{}
                                  : options.bounds;
  std::vector<Variable> vars;
  for (const auto& p : job.model->parameters()) {
    const ValueBounds b = bounds.for_parameter(p);
    Variable v{p, b.lower, b.upper, 0.0};
    const double start = p == "C_A" ? vehicle.C_A : p[0] == 'R' ? vehicle.R_a : 0.0;
    if (start > 0) v.initial = std::clamp(start, b.lower, b.upper);
    vars.push_back(v);
  }
  return vars;
}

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
  c.set.extra_constraints = 1;
  return c;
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
  r.mechanical = mechanical_equivalents(vehicle, r.values);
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

CandidateResult optimise_job(const Job& job, const std::vector<Job>& jobs,
                             const runtime::VehicleParameters& vehicle,
                             const DesignOptions& options, const DesignEvaluator& evaluator,
                             const References& ref, const std::string& hash,
                             const std::vector<std::vector<double>>& extra_starts = {},
                             const std::string& note = "") {
  const runtime::NetworkModel& model = *job.model;
  const std::vector<Variable> vars = variables_of(job, vehicle, options);
  const bool peak = options.cost.norm == runtime::CostNorm::kPeak;
  runtime::ChannelWorkspace workspace;
  std::vector<double> bound(vars.size());
  const EvaluationFunction f = [&](std::span<const double> x) {
    bound.assign(x.begin(), x.end());
    const PointCost c =
        evaluate_point(model, vehicle, evaluator, bound, workspace, options.max_pole_magnitude);
    if (!c.ok) return Evaluation{0.0, 0.0, false, c.message};
    // Scaled to O(1); the signs are exact (no rounding of a ratio near 1). peak |theta| <=
    // theta_ref is split into its two smooth parts, max theta and -min theta.
    Evaluation e{c.J / ref.J,
                 (c.roll_max - ref.theta) / ref.theta,
                 true,
                 "",
                 {(-c.roll_min - ref.theta) / ref.theta}};
    // The peak cost max(max F_R, -min F_R) as its two smooth parts (epigraph local search).
    if (peak) e.f_parts = {c.force_max / ref.J, -c.force_min / ref.J};
    return e;
  };
  runtime::SensitivityWorkspace sensitivity;
  const EvaluationFunction f_with_gradient = [&](std::span<const double> x) {
    bound.assign(x.begin(), x.end());
    const PointCostGradient c = evaluate_point_with_gradient(
        model, vehicle, evaluator, bound, sensitivity, options.max_pole_magnitude);
    if (!c.cost.ok) return Evaluation{0.0, 0.0, false, c.cost.message};
    const auto row = [](const Eigen::VectorXd& d, double scale) {
      std::vector<double> out(static_cast<std::size_t>(d.size()));
      for (Eigen::Index i = 0; i < d.size(); ++i) out[static_cast<std::size_t>(i)] = scale * d(i);
      return out;
    };
    // The same scaled functions as f, and their gradients (docs/MODEL.md §10.1).
    Evaluation e{c.cost.J / ref.J,
                 (c.cost.roll_max - ref.theta) / ref.theta,
                 true,
                 "",
                 {(-c.cost.roll_min - ref.theta) / ref.theta}};
    e.dg = row(c.d_roll_max, 1.0 / ref.theta);
    e.dg_extra = {row(c.d_roll_min, -1.0 / ref.theta)};
    if (peak) {
      e.f_parts = {c.cost.force_max / ref.J, -c.cost.force_min / ref.J};
      e.df_parts = {row(c.d_force_max, 1.0 / ref.J), row(c.d_force_min, -1.0 / ref.J)};
    } else {
      e.df = row(c.d_J, 1.0 / ref.J);
    }
    return e;
  };
  const std::uint64_t seed = candidate_seed(options.seed, job.id, model.signature());
  CertifiedSearchOptions so = search_options(options, vars.size(), seed);
  std::string note_gradient;
  if (model.has_branch_jacobian()) {
    so.set.evaluate_with_gradient = f_with_gradient;
    so.polish_evaluations = options.gradient_polish;
  } else if (so.set.local == LocalAlgorithm::kSlsqp || so.set.local == LocalAlgorithm::kCcsaq) {
    so.set.local = LocalAlgorithm::kCobyla;
    note_gradient = "no gradients for this model (no branch Jacobian): LN_COBYLA used; ";
  }
  so.set.objective_parts = peak ? 2 : 0;
  so.warm_starts = warm_starts(job, jobs, vars);
  so.warm_starts.insert(so.warm_starts.end(), extra_starts.begin(), extra_starts.end());
  const CertifiedSearchResult search = certified_search(vars, f, so);
  const OptimizeResult& res = search.best;

  CandidateResult r;
  r.id = job.id;
  r.expr = model.expr();
  r.role = job.role;
  r.family = job.family;
  r.parameters = model.parameters();
  for (std::size_t i = 0; i < vars.size(); ++i) {
    r.values[vars[i].name] = res.x[i];
    if (res.on_bound[i] != BoundHit::kNone) r.on_bound[vars[i].name] = to_string(res.on_bound[i]);
  }
  r.mechanical = mechanical_equivalents(vehicle, r.values);
  // The reported numbers come from one more evaluation of the returned point, in SI units.
  const PointCost c =
      evaluate_point(model, vehicle, evaluator, res.x, workspace, options.max_pole_magnitude);
  fill_point(r, c, ref);
  r.feasible = res.usable() && c.ok && c.peak_roll <= ref.theta;
  r.evaluations = search.evaluations;
  r.certified = search.certified;
  r.spread_pct = search.spread_pct;
  r.starts = static_cast<int>(search.sets.size());
  for (const StartSetOutcome& set : search.sets) r.start_set_J.push_back(set.f * ref.J);
  r.warm_set = !search.sets.empty() && search.sets.front().warm;
  record_limits(r, job, jobs);
  adopt_better_limit(r, job, jobs, vehicle);
  r.status = to_string(res.status);
  r.message = note + note_gradient + search.message + "; best set: " + res.message +
              (r.at_limit ? "; the limit " + r.reduces_to +
                                " is better than any point inside the "
                                "bounds: reported as this candidate's optimum"
                          : "");
  r.seconds = search.seconds;
  r.seed = seed;
  r.config_hash = hash;
  return r;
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

// A family member: its own values that realise the representative's optimum (same G(s)),
// checked by evaluating the member there. Empty when that fails (the member is then optimised
// on its own, from the best fit); `why` says why.
std::optional<CandidateResult> realise_family_member(
    const Job& job, const std::vector<Job>& jobs, const runtime::VehicleParameters& vehicle,
    const DesignOptions& options, const DesignEvaluator& evaluator, const References& ref,
    const std::string& hash, std::vector<double>& best_fit, std::string& why) {
  const auto t0 = std::chrono::steady_clock::now();
  const Job& rep = jobs[*job.family_source];
  const Job& source = realising_job(jobs, *job.family_source);
  const CandidateResult& target = *source.out;
  if (!target.feasible || !usable_status(target.status)) {
    why = "its family's representative " + rep.id + " has no feasible optimum; ";
    return std::nullopt;
  }
  const std::vector<Variable> vars = variables_of(job, vehicle, options);
  std::vector<double> by_name;  // equally named parameters start at the target's values
  for (const Variable& v : vars) {
    const auto it = target.values.find(v.name);
    by_name.push_back(it == target.values.end() ? 0.0 : std::clamp(it->second, v.lower, v.upper));
  }
  const runtime::BranchOperator G = source.model->branch(bound_values(*source.model, target));
  const std::uint64_t seed = candidate_seed(options.seed, job.id, job.model->signature());
  const FamilyRealisation fit = realise_branch(*job.model, vars, G, {by_name}, seed);
  if (!fit.values.empty()) best_fit = fit.values;
  if (!fit.realised) {
    why = "no values inside its bounds realise its family's optimum (" + rep.id +
          ", closest G(s) " + runtime::format_number(fit.mismatch) + " relative); ";
    return std::nullopt;
  }
  runtime::ChannelWorkspace workspace;
  const PointCost c = evaluate_point(*job.model, vehicle, evaluator, fit.values, workspace,
                                     options.max_pole_magnitude);
  if (!c.ok || !(c.peak_roll <= ref.theta) || !(std::abs(c.J - target.J) <= 1e-6 * target.J)) {
    why = "its values realising the optimum of " + rep.id + " evaluate to " +
          (c.ok ? "J = " + runtime::format_number(c.J) + " N, peak roll " +
                      runtime::format_number(c.peak_roll * kRadToDeg) + " deg"
                : c.message) +
          "; ";
    return std::nullopt;
  }
  CandidateResult r;
  r.id = job.id;
  r.expr = job.model->expr();
  r.role = job.role;
  r.family = job.family;
  r.parameters = job.model->parameters();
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
              " relative at " + std::to_string(kFitFrequencies) +
              " frequencies; not optimised separately" +
              (r.at_limit ? "; the limit " + r.reduces_to + " is better still" : "");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.seed = seed;
  r.config_hash = hash;
  return r;
}

CandidateResult run_job(const Job& job, const std::vector<Job>& jobs,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const DesignEvaluator& evaluator, const References& ref,
                        const std::string& hash) {
  if (!job.family_source) return optimise_job(job, jobs, vehicle, options, evaluator, ref, hash);
  std::vector<double> fit;
  std::string why;
  if (auto r = realise_family_member(job, jobs, vehicle, options, evaluator, ref, hash, fit, why)) {
    return std::move(*r);
  }
  std::vector<std::vector<double>> starts;
  if (!fit.empty()) starts.push_back(fit);
  return optimise_job(job, jobs, vehicle, options, evaluator, ref, hash, starts,
                      "optimised on its own: " + why);
}

void check_candidates(const runtime::NetworkModel& benchmark,
                      const std::vector<DesignCandidate>& candidates,
                      const DesignOptions& options) {
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const std::string& id = candidates[i].report_id();
    for (const auto& p : candidates[i].model.parameters()) (void)options.bounds.for_parameter(p);
    for (std::size_t k = 0; k < i; ++k) {
      if (candidates[k].report_id() == id) {
        throw OptionError("candidate id " + id + " appears twice");
      }
    }
    if (id == "benchmark" || id == "optimised_benchmark") {
      throw OptionError("candidate id '" + id + "' is reserved");
    }
    for (const LimitLink& l : candidates[i].limits) {
      if (l.candidate >= candidates.size() || l.candidate == i) {
        throw OptionError("candidate " + id + ": limit link to candidate index " +
                          std::to_string(l.candidate) + " is out of range");
      }
    }
  }
  for (const auto& p : benchmark.parameters()) (void)options.bounds.for_parameter(p);
}

CandidateResult benchmark_result(const runtime::NetworkModel& benchmark,
                                 const runtime::VehicleParameters& vehicle,
                                 const std::vector<double>& bound, const PointCost& bc,
                                 const References& ref) {
  CandidateResult b;
  b.id = "benchmark";
  b.expr = benchmark.expr();
  b.role = "benchmark";
  b.parameters = benchmark.parameters();
  for (std::size_t i = 0; i < bound.size(); ++i) b.values[b.parameters[i]] = bound[i];
  b.mechanical = mechanical_equivalents(vehicle, b.values);
  fill_point(b, bc, ref);
  b.feasible = true;
  b.evaluations = 1;
  b.certified = true;
  b.status = "evaluated";
  b.message = "the benchmark as is (vehicle R_a and C_A)";
  return b;
}

bool same_family(const CandidateResult& a, const CandidateResult& b) {
  return !a.family.empty() && a.family == b.family;
}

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

// One model per family mark: the candidate with the family's id, else its first member.
FamilySeparation family_separation(const std::vector<DesignCandidate>& candidates) {
  std::vector<std::string> ids;
  std::vector<const runtime::NetworkModel*> models;
  for (const DesignCandidate& c : candidates) {
    if (c.family.empty()) continue;
    const auto seen = std::find(ids.begin(), ids.end(), c.family);
    if (seen == ids.end()) {
      ids.push_back(c.family);
      models.push_back(&c.model);
    } else if (c.report_id() == c.family) {
      models[static_cast<std::size_t>(seen - ids.begin())] = &c.model;
    }
  }
  return separate_families(models, ids);
}

}  // namespace

DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<DesignCandidate>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        RunLog* log, const ProgressFunction& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  vehicle.validate();
  check_candidates(benchmark, candidates, options);

  DesignReport report;
  report.vehicle = vehicle;
  report.options = options;
  const DesignEvaluator evaluator(vehicle, options.cost);

  // The benchmark as is: the references of the cost and of the constraint.
  runtime::ChannelWorkspace workspace;
  const std::vector<double> bench_bound = benchmark.bind(vehicle, {});
  const PointCost bc = evaluate_point(benchmark, vehicle, evaluator, bench_bound, workspace,
                                      options.max_pole_magnitude);
  if (!bc.ok || !(bc.J > 0) || !(bc.peak_roll > 0)) {
    throw ModelError("the benchmark (R_a = " + runtime::format_number(vehicle.R_a) +
                     " Pa s/m^3, C_A = " + runtime::format_number(vehicle.C_A) +
                     " m^3/Pa) cannot be the reference: " +
                     (bc.ok ? "J = " + runtime::format_number(bc.J) + " N, peak roll = " +
                                  runtime::format_number(bc.peak_roll) + " rad (both must be > 0)"
                            : bc.message));
  }
  const References ref{bc.J, bc.peak_roll};
  report.theta_ref_deg = ref.theta * kRadToDeg;
  report.benchmark = benchmark_result(benchmark, vehicle, bench_bound, bc, ref);

  // Jobs: the optimised benchmark (job 0), then every candidate (job i + 1).
  report.candidates.resize(candidates.size());
  std::vector<Job> jobs;
  jobs.push_back({&benchmark,
                  "optimised_benchmark",
                  "optimised_benchmark",
                  "",
                  &report.optimised_benchmark,
                  {},
                  std::nullopt});
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Job j{&candidates[i].model, "candidate",           candidates[i].report_id(),
          candidates[i].family, &report.candidates[i], candidates[i].limits,
          std::nullopt};
    for (LimitLink& l : j.limits) ++l.candidate;
    jobs.push_back(std::move(j));
  }
  // A member whose family's representative (the candidate with the family's id) is in the
  // study realises its optimum (docs/DESIGN.md, "Families").
  for (std::size_t k = 1; k < jobs.size(); ++k) {
    if (jobs[k].family.empty() || jobs[k].family == jobs[k].id) continue;
    for (std::size_t r = 1; r < jobs.size(); ++r) {
      if (jobs[r].id == jobs[k].family && jobs[r].family == jobs[k].family) {
        jobs[k].family_source = r;
      }
    }
  }
  std::vector<std::vector<std::size_t>> deps(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    for (const LimitLink& l : jobs[k].limits) deps[k].push_back(l.candidate);
    if (jobs[k].family_source) deps[k].push_back(*jobs[k].family_source);
  }
  // Hashes in dependency order: a candidate's hash covers those it starts from.
  std::vector<std::string> hashes(jobs.size());
  std::vector<char> hashed(jobs.size(), 0);
  run_with_dependencies(jobs.size(), deps, 1, [&](std::size_t k) {
    std::vector<std::string> from;
    for (const LimitLink& l : jobs[k].limits) from.push_back(hashes[l.candidate]);
    if (jobs[k].family_source) from.push_back("family:" + hashes[*jobs[k].family_source]);
    hashes[k] = config_hash(vehicle, options, *jobs[k].model, jobs[k].role, jobs[k].id, from);
  });

  int done = 0;
  const int total = static_cast<int>(jobs.size());
  std::mutex mutex;
  std::vector<char> reused(jobs.size(), 0);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    std::optional<CandidateResult> stored = log ? log->find(hashes[k]) : std::nullopt;
    if (stored && stored->id == jobs[k].id) {
      *jobs[k].out = std::move(*stored);
      jobs[k].out->reused = true;
      jobs[k].out->family = jobs[k].family;
      reused[k] = 1;
      ++report.reused;
      ++done;
      if (progress) progress({done, total, jobs[k].out});
    }
  }
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, total - report.reused));
  report.threads = threads;
  run_with_dependencies(jobs.size(), deps, threads, [&](std::size_t k) {
    if (reused[k]) return;
    CandidateResult r = run_job(jobs[k], jobs, vehicle, options, evaluator, ref, hashes[k]);
    if (log) log->append(r);
    std::lock_guard<std::mutex> lock(mutex);
    *jobs[k].out = std::move(r);
    ++done;
    if (progress) progress({done, total, jobs[k].out});
  });
  rank(report, ref.J);
  report.family_separation = family_separation(candidates);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace hisnet::optimization
