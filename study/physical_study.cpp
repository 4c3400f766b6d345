#include "study/physical_study.h"

#include <functional>
#include <mutex>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/optimizer_presets.h"
#include "study/config_hash.h"
#include "study/job_runner.h"

namespace hisnet::study {

using namespace physical;  // the physical evaluator this study optimises

namespace {

using runtime::format_number;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct OptimisationOutcome {
  PhysicalDesign design;
  std::vector<double> x;  ///< the design variables' values (design_variables order)
  nlohmann::json summary;
};

// Minimises J/J_ref subject to max(roll/roll_ref − 1, part-limit violation) <= 0 over the
// design variables of `start`.
OptimisationOutcome optimise_design(const PhysicalCostEvaluator& evaluator,
                                    const PhysicalParameters& params, const PhysicalDesign& start,
                                    const std::string& label, double J_ref, double roll_ref,
                                    const PhysicalStageOptions& options, std::uint64_t seed,
                                    const std::function<void()>& evaluated) {
  const auto dvs = design_variables(start, params, options.rules);
  std::vector<optimization::Variable> vars;
  for (const auto& dv : dvs) {
    const double margin = std::pow(dv.upper / dv.lower, 1e-3);
    const double x0 = std::clamp(dv.get(start), dv.lower * margin, dv.upper / margin);
    vars.push_back({dv.name, dv.lower, dv.upper, x0});
  }
  auto evaluate = [&](std::span<const double> x) {
    PhysicalDesign d = start;
    for (std::size_t i = 0; i < dvs.size(); ++i) dvs[i].set(d, x[i]);
    const PhysicalCostResult r = evaluator.evaluate(d.apply(params), d.branch, label);
    if (evaluated) evaluated();
    optimization::Evaluation e;
    if (!r.ok) {
      e.ok = false;
      e.message = r.message;
      return e;
    }
    e.f = r.J / J_ref;
    e.g = std::max(r.peak_roll / roll_ref - 1.0, r.violation);
    return e;
  };
  const optimization::OptimizerOptions oo =
      optimization::presets::physical_design(options.budget, options.max_seconds, seed);
  const optimization::OptimizeResult res = optimization::optimize(vars, evaluate, oo);
  OptimisationOutcome out;
  out.design = start;
  out.x = res.x;
  if (!res.x.empty())
    for (std::size_t i = 0; i < dvs.size(); ++i) dvs[i].set(out.design, res.x[i]);
  nlohmann::json bounds = nlohmann::json::object();
  for (std::size_t i = 0; i < vars.size() && i < res.on_bound.size(); ++i)
    if (res.on_bound[i] != optimization::BoundHit::kNone)
      bounds[vars[i].name] = optimization::to_string(res.on_bound[i]);
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : res.stages)
    stages.push_back(
        {{"algorithm", s.algorithm}, {"result", s.result}, {"evaluations", s.evaluations}});
  nlohmann::json variables = nlohmann::json::array();
  for (const auto& v : vars)
    variables.push_back(
        {{"name", v.name}, {"lower", v.lower}, {"upper", v.upper}, {"initial", v.initial}});
  out.summary = {{"status", optimization::to_string(res.status)},
                 {"message", res.message},
                 {"feasible", res.feasible},
                 {"usable", res.usable()},
                 {"evaluations", res.evaluations},
                 {"failed_evaluations", res.failed_evaluations},
                 {"first_failure", res.first_failure},
                 {"seconds", res.seconds},
                 {"objective_J_over_benchmark", res.f},
                 {"constraint", res.g},
                 {"on_bound", bounds},
                 {"variables", variables},
                 {"stages", stages},
                 {"seed", seed}};
  return out;
}

// What both optimisations' results depend on: the vehicle, the (unsized) physical parameters,
// the network and its linear optimum, and the options that change an optimised design.
nlohmann::ordered_json stage_setting(const runtime::VehicleParameters& vehicle,
                                     const PhysicalParameters& params, const SpNetwork& network,
                                     const std::map<std::string, double>& linear_values,
                                     const PhysicalStageOptions& options) {
  nlohmann::ordered_json o = options.to_json();
  o.erase("parallel");
  o.erase("assess");
  o.erase("rough_road");
  nlohmann::ordered_json linear = nlohmann::ordered_json::object();
  for (const auto& [name, value] : linear_values) linear[name] = value;
  return {{"format", kPhysicalResultFormat}, {"vehicle", vehicle.to_json()},
          {"params", params.to_json()},      {"network", network.to_string()},
          {"linear_values", linear},         {"options", o}};
}

std::string job_hash(nlohmann::ordered_json setting, const std::string& role) {
  setting["role"] = role;
  return hash_hex(setting);
}

// A stored optimisation as the result: the design variables' values put into the start design.
// False (recompute) when the record does not fit this start (another variable list).
bool adopt_record(const nlohmann::json& record, const PhysicalDesign& start,
                  const PhysicalParameters& params, const PhysicalStageOptions& options,
                  OptimisationOutcome& out) {
  const auto dvs = design_variables(start, params, options.rules);
  const auto& names = record.at("variables");
  const auto& x = record.at("x");
  if (names.size() != dvs.size() || x.size() != dvs.size()) return false;
  out.design = start;
  out.x.clear();
  for (std::size_t i = 0; i < dvs.size(); ++i) {
    if (names[i].get<std::string>() != dvs[i].name) return false;
    out.x.push_back(x[i].get<double>());
    dvs[i].set(out.design, out.x.back());
  }
  out.summary = record.at("summary");
  out.summary["reused"] = true;
  return true;
}

nlohmann::ordered_json outcome_record(const StudyJob& job, const OptimisationOutcome& outcome,
                                      const PhysicalStageOptions& options,
                                      const PhysicalParameters& params) {
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  nlohmann::ordered_json x = nlohmann::ordered_json::array();
  for (const auto& dv : design_variables(outcome.design, params, options.rules)) {
    names.push_back(dv.name);
  }
  for (double v : outcome.x) x.push_back(v);
  return {{"format", kPhysicalResultFormat},
          {"config_hash", job.config_hash},
          {"id", job.id},
          {"variables", names},
          {"x", x},
          {"summary", outcome.summary}};
}

}  // namespace

nlohmann::ordered_json PhysicalStageOptions::to_json() const {
  return {{"cost", cost.to_json()},
          {"rules", rules.to_json()},
          {"rough_road", rough_road.to_json()},
          {"budget", budget},
          {"max_seconds", max_seconds},
          {"seed", seed},
          {"parallel", parallel},
          {"fit_iterations", fit_iterations},
          {"assess", assess}};
}

void PhysicalStageOptions::validate() const {
  using runtime::Interval;
  using runtime::OptionError;
  runtime::require_in_interval<OptionError>("budget", budget, Interval{10.0, 1e7}, "evaluations");
  runtime::require_in_interval<OptionError>("max_seconds", max_seconds, Interval{0.0, 1e6, true},
                                            "s");
  runtime::require_in_interval<OptionError>("fit_iterations", fit_iterations, Interval{1.0, 100.0},
                                            "-");
  rules.bounds.validate();
  rough_road.validate();
  cost.solver.validate();
}

namespace {

// The roll and part limits hold, against the physical benchmark's peak roll.
bool feasible_design(const PhysicalCostResult& c, double roll_ref) {
  return c.ok && std::max(c.peak_roll / roll_ref - 1.0, c.violation) <= 0.0;
}

// 1. The physical benchmark by the least-squares orifice fit, evaluated over the full windows.
void size_benchmark(PhysicalStageReport& rep, const runtime::VehicleParameters& vehicle,
                    const PhysicalParameters& params, const PhysicalStageOptions& options,
                    const PhysicalCostEvaluator& reporter) {
  rep.sizing = size_physical_benchmark(vehicle, params, options.cost, options.fit_iterations);
  rep.params = rep.sizing.params;
  rep.benchmark.label = "physical benchmark";
  rep.benchmark.id = "physical_benchmark";
  rep.benchmark.role = "benchmark";
  rep.benchmark.network = rep.sizing.branch.network.to_string();
  rep.benchmark.design.branch = rep.sizing.branch;
  rep.benchmark.design.accumulator_volume = rep.params.accumulator.volume;
  rep.benchmark.design.precharge_pressure = rep.params.accumulator.precharge_pressure;
  rep.benchmark.cost = reporter.evaluate(rep.params, rep.sizing.branch, rep.benchmark.label);
  if (!rep.benchmark.cost.ok)
    throw runtime::ModelError("the physical benchmark cannot be evaluated: " +
                              rep.benchmark.cost.message);
  // The roll reference is its own peak; the physical limits (cavitation and lift-off unless
  // allowed) still decide whether it is a design at all.
  rep.benchmark.feasible = rep.benchmark.cost.violation <= 0.0;
}

// The realisation's starting point from the linear optimum.
InitialDesign realisation_start(PhysicalStageReport& rep, const SpNetwork& network,
                                const std::map<std::string, double>& linear_values,
                                const PhysicalStageOptions& options,
                                const PhysicalCostEvaluator& reporter) {
  InitialDesign init = initial_design(network, linear_values, rep.params,
                                      rep.benchmark.cost.peak_branch_flow, options.rules);
  rep.realised_start.label = "realised (start: linear optimum)";
  rep.realised_start.id = "realised_start";
  rep.realised_start.role = "start";
  rep.realised_start.network = network.to_string();
  rep.realised_start.design = init.design;
  rep.realised_start.adjustments = init.adjustments;
  rep.realised_start.cost =
      reporter.evaluate(init.design.apply(rep.params), init.design.branch, "realisation start");
  rep.realised_start.feasible =
      feasible_design(rep.realised_start.cost, rep.benchmark.cost.peak_roll);
  return init;
}

// 2 + 3. The two optimisations, independent jobs of the job runner (both constrained by the
// physical benchmark's roll); each finished one is stored, so a rerun reuses it.
std::vector<StudyJob> optimisation_jobs(const nlohmann::ordered_json& setting) {
  return {{"optimised_physical_benchmark", job_hash(setting, "optimised_physical_benchmark"), {}},
          {"realised", job_hash(setting, "realised"), {}}};
}

std::vector<OptimisationOutcome> run_optimisations(const PhysicalStageReport& rep,
                                                   const PhysicalDesign& realisation,
                                                   const std::vector<StudyJob>& jobs,
                                                   const PhysicalCostEvaluator& evaluator,
                                                   const PhysicalStageOptions& options,
                                                   ResultStore* store,
                                                   const PhysicalProgressCallback& progress) {
  const std::vector<const PhysicalDesign*> starts{&rep.benchmark.design, &realisation};
  // One count over both optimisations; the callback is told under a lock (two threads).
  std::mutex progress_mutex;
  long evaluations = 0;
  const auto started = Clock::now();
  const std::function<void()> evaluated = [&] {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    ++evaluations;
    progress({evaluations, 2L * options.budget, seconds_since(started)});
  };
  std::vector<OptimisationOutcome> outcomes(2);
  JobCallbacks callbacks;
  callbacks.reuse = [&](std::size_t k, const nlohmann::json& record) {
    return adopt_record(record, *starts[k], rep.params, options, outcomes[k]);
  };
  callbacks.compute = [&](std::size_t k) {
    outcomes[k] = optimise_design(
        evaluator, rep.params, *starts[k],
        k == 0 ? "optimised physical benchmark candidate" : "realised candidate",
        rep.benchmark.cost.J, rep.benchmark.cost.peak_roll, options, options.seed + k, evaluated);
    return outcome_record(jobs[k], outcomes[k], options, rep.params);
  };
  run_jobs(jobs, options.parallel ? 2 : 1, store, callbacks);
  return outcomes;
}

// An optimised design, evaluated over the full windows.
void finish_design(StageDesign& d, const char* label, const StudyJob& job, const char* role,
                   const OptimisationOutcome& o, const std::string& network,
                   const PhysicalStageReport& rep, const PhysicalCostEvaluator& reporter) {
  d.label = label;
  d.id = job.id;
  d.role = role;
  d.config_hash = job.config_hash;
  d.network = network;
  d.design = o.design;
  d.optimisation = o.summary;
  d.cost = reporter.evaluate(d.design.apply(rep.params), d.design.branch, label);
  d.feasible = feasible_design(d.cost, rep.benchmark.cost.peak_roll);
}

// The realised gain's uncertainty from the solver: both optimised designs again at a 100x
// tighter relative tolerance (issue 15: "the same design at rtol 1e-4 and 1e-6"). A step count
// ~5x larger is allowed (BDF2's steps grow as rtol^(-1/3)), so a design the stage's solver
// integrates is not lost to the step cap here.
void solver_uncertainty(PhysicalStageReport& rep, const runtime::VehicleParameters& vehicle,
                        const PhysicalCostOptions& full_window) {
  const StageDesign& ob = rep.optimised_benchmark;
  const StageDesign& re = rep.realised;
  PhysicalCostOptions tight = full_window;
  tight.solver.rtol = full_window.solver.rtol / 100.0;
  tight.solver.max_total_steps = full_window.solver.max_total_steps * 10;
  rep.tight_rtol = tight.solver.rtol;
  if (!ob.cost.ok || !re.cost.ok) return;
  const PhysicalCostEvaluator tight_reporter(vehicle, tight);
  const PhysicalCostResult t_ob =
      tight_reporter.evaluate(ob.design.apply(rep.params), ob.design.branch, ob.label);
  const PhysicalCostResult t_re =
      tight_reporter.evaluate(re.design.apply(rep.params), re.design.branch, re.label);
  if (!t_ob.ok || !t_re.ok) return;
  rep.J_tight_optimised_benchmark = t_ob.J;
  rep.J_tight_realised = t_re.J;
  rep.improvement_uncertainty_pct =
      100.0 * (std::abs(ob.cost.J - t_ob.J) + std::abs(re.cost.J - t_re.J)) / ob.cost.J;
  rep.improvement_established =
      rep.improvement_pct > rep.improvement_uncertainty_pct && ob.feasible && re.feasible;
}

// 4. The three designs over the bump, the fishhook and the rough road.
void assess(PhysicalStageReport& rep, const runtime::VehicleParameters& vehicle,
            const PhysicalStageOptions& options) {
  const BumpExcitation bump(options.cost.bump);
  const FishhookExcitation hook(vehicle, options.cost.fishhook, options.cost.solver.sample_step);
  const RoughRoadExcitation road(options.rough_road, options.cost.solver.sample_step);
  RunOptions ro;
  ro.solver = options.cost.solver;
  for (const StageDesign* d : {&rep.benchmark, &rep.optimised_benchmark, &rep.realised}) {
    if (!d->cost.ok) continue;
    const PhysicalHisModel model(vehicle, d->design.apply(rep.params), d->design.branch);
    for (const Excitation* e :
         {static_cast<const Excitation*>(&bump), static_cast<const Excitation*>(&hook),
          static_cast<const Excitation*>(&road)}) {
      AssessmentRun a;
      a.design = d->label;
      a.excitation = e->name();
      a.run = simulate(model, *e, ro, d->label + ", " + e->name());
      a.flags = a.run.limits.flags(model, e->name());
      rep.assessment.push_back(std::move(a));
    }
  }
}

}  // namespace

PhysicalStageReport run_physical_stage(const runtime::VehicleParameters& vehicle,
                                       const PhysicalParameters& params, const SpNetwork& network,
                                       const std::map<std::string, double>& linear_values,
                                       const PhysicalStageOptions& options, ResultStore* store,
                                       const PhysicalProgressCallback& progress) {
  const auto start = Clock::now();
  if (store && store->format() != kPhysicalResultFormat) {
    throw runtime::OptionError("result store '" + store->path() + "' holds format '" +
                               store->format() + "', not the physical study's '" +
                               kPhysicalResultFormat + "'");
  }
  options.validate();
  vehicle.validate();
  params.validate();
  PhysicalStageReport rep;
  rep.linear_values = linear_values;
  // The optimiser's evaluator ends a run when a part leaves its limits (infeasible anyway);
  // every reported design is evaluated over the full windows.
  const PhysicalCostEvaluator evaluator(vehicle, options.cost);
  PhysicalCostOptions full_window = options.cost;
  full_window.stop_at_limit = false;
  const PhysicalCostEvaluator reporter(vehicle, full_window);

  auto t = Clock::now();
  size_benchmark(rep, vehicle, params, options, reporter);
  rep.seconds_sizing = seconds_since(t);
  const InitialDesign init = realisation_start(rep, network, linear_values, options, reporter);

  t = Clock::now();
  const auto jobs =
      optimisation_jobs(stage_setting(vehicle, params, network, linear_values, options));
  const auto outcomes =
      run_optimisations(rep, init.design, jobs, evaluator, options, store, progress);
  rep.seconds_optimisation = seconds_since(t);
  finish_design(rep.optimised_benchmark, "optimised physical benchmark", jobs[0],
                "optimised_benchmark", outcomes[0], rep.benchmark.network, rep, reporter);
  finish_design(rep.realised, "realised", jobs[1], "realised", outcomes[1], network.to_string(),
                rep, reporter);
  rep.realised.adjustments = init.adjustments;
  rep.improvement_pct = 100.0 * (rep.optimised_benchmark.cost.J - rep.realised.cost.J) /
                        rep.optimised_benchmark.cost.J;
  rep.threads = options.parallel ? 2 : 1;
  rep.policy = options.cost.policy;
  solver_uncertainty(rep, vehicle, full_window);

  t = Clock::now();
  if (options.assess) assess(rep, vehicle, options);
  rep.seconds_assessment = seconds_since(t);
  rep.seconds = seconds_since(start);
  return rep;
}

}  // namespace hisnet::study
