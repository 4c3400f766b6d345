#include "physical/physical_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <numbers>
#include <sstream>
#include <thread>

#include "runtime/errors.h"
#include "runtime/number_format.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/optimizer_presets.h"
#include "runtime/validation.h"

namespace hisnet::physical {
namespace {

using runtime::format_number;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct OptimisationOutcome {
  PhysicalDesign design;
  nlohmann::json summary;
};

// Minimises J/J_ref subject to max(roll/roll_ref − 1, part-limit violation) <= 0 over the
// design variables of `start`.
OptimisationOutcome optimise_design(const PhysicalCostEvaluator& evaluator,
                                    const PhysicalParameters& params, const PhysicalDesign& start,
                                    const std::string& label, double J_ref, double roll_ref,
                                    const PhysicalStageOptions& options, std::uint64_t seed) {
  const auto dvs = design_variables(start, params, options.rules.bounds);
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

nlohmann::json design_json(const StageDesign& d) {
  nlohmann::json j;
  j["network"] = d.network;
  j["J"] = d.cost.J;
  j["peak_roll_deg"] = d.cost.peak_roll * kRadToDeg;
  j["feasible"] = d.feasible;
  j["parameters"] = d.design.parameters_json();
  j["flags"] = d.cost.flags;
  j["limits"] = {{"bump", d.cost.bump_limits.to_json()},
                 {"fishhook", d.cost.fishhook_limits.to_json()},
                 {"violation", d.cost.violation}};
  if (!d.cost.ok) j["error"] = d.cost.message;
  if (!d.optimisation.is_null()) j["optimisation"] = d.optimisation;
  if (!d.adjustments.empty()) j["start_adjustments"] = d.adjustments;
  return j;
}

std::string parameter_text(const PhysicalDesign& d) {
  std::string out;
  const nlohmann::json params = d.parameters_json();
  for (const auto& [name, v] : params.items()) {
    if (name.find("piston_mass") != std::string::npos ||
        name.find("travel_limit") != std::string::npos)
      continue;
    out += (out.empty() ? "" : ", ") + name + " = " + format_number(v["value"].get<double>()) +
           " " + v["unit"].get<std::string>();
  }
  return out;
}

}  // namespace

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

PhysicalStageReport run_physical_stage(const runtime::VehicleParameters& vehicle,
                                       const PhysicalParameters& params, const SpNetwork& network,
                                       const std::map<std::string, double>& linear_values,
                                       const PhysicalStageOptions& options) {
  const auto start = Clock::now();
  options.validate();
  vehicle.validate();
  params.validate();
  PhysicalStageReport rep;
  rep.linear_values = linear_values;

  // 1. Physical benchmark by the least-squares orifice fit.
  auto t = Clock::now();
  rep.sizing = size_physical_benchmark(vehicle, params, options.cost, options.fit_iterations);
  rep.params = rep.sizing.params;
  // The optimiser's evaluator ends a run when a part leaves its limits (infeasible anyway);
  // every reported design is evaluated over the full windows.
  const PhysicalCostEvaluator evaluator(vehicle, options.cost);
  PhysicalCostOptions full_window = options.cost;
  full_window.stop_at_limit = false;
  const PhysicalCostEvaluator reporter(vehicle, full_window);
  rep.benchmark.label = "physical benchmark";
  rep.benchmark.network = rep.sizing.branch.network.to_string();
  rep.benchmark.design.branch = rep.sizing.branch;
  rep.benchmark.design.accumulator_volume = rep.params.accumulator.volume;
  rep.benchmark.design.precharge_pressure = rep.params.accumulator.precharge_pressure;
  rep.benchmark.cost = reporter.evaluate(rep.params, rep.sizing.branch, rep.benchmark.label);
  if (!rep.benchmark.cost.ok)
    throw runtime::ModelError("the physical benchmark cannot be evaluated: " +
                              rep.benchmark.cost.message);
  rep.benchmark.feasible = true;
  const double J_ref = rep.benchmark.cost.J;
  const double roll_ref = rep.benchmark.cost.peak_roll;
  rep.seconds_sizing = seconds_since(t);

  // The realisation's starting point from the linear optimum.
  const InitialDesign init = initial_design(network, linear_values, rep.params,
                                            rep.benchmark.cost.peak_branch_flow, options.rules);
  rep.realised_start.label = "realised (start: linear optimum)";
  rep.realised_start.network = network.to_string();
  rep.realised_start.design = init.design;
  rep.realised_start.adjustments = init.adjustments;
  rep.realised_start.cost =
      reporter.evaluate(init.design.apply(rep.params), init.design.branch, "realisation start");
  rep.realised_start.feasible =
      rep.realised_start.cost.ok && std::max(rep.realised_start.cost.peak_roll / roll_ref - 1.0,
                                             rep.realised_start.cost.violation) <= 0.0;

  // 2 + 3. The two optimisations (independent: both constrained by the benchmark's roll).
  t = Clock::now();
  OptimisationOutcome bench_out, real_out;
  std::exception_ptr bench_error, real_error;
  auto run_bench = [&] {
    try {
      bench_out = optimise_design(evaluator, rep.params, rep.benchmark.design,
                                  "optimised physical benchmark candidate", J_ref, roll_ref,
                                  options, options.seed);
    } catch (...) {
      bench_error = std::current_exception();
    }
  };
  auto run_real = [&] {
    try {
      real_out = optimise_design(evaluator, rep.params, init.design, "realised candidate", J_ref,
                                 roll_ref, options, options.seed + 1);
    } catch (...) {
      real_error = std::current_exception();
    }
  };
  if (options.parallel) {
    std::thread worker(run_bench);
    run_real();
    worker.join();
  } else {
    run_bench();
    run_real();
  }
  if (bench_error) std::rethrow_exception(bench_error);
  if (real_error) std::rethrow_exception(real_error);
  rep.seconds_optimisation = seconds_since(t);

  auto finish = [&](StageDesign& d, const char* label, const OptimisationOutcome& o,
                    const std::string& net) {
    d.label = label;
    d.network = net;
    d.design = o.design;
    d.optimisation = o.summary;
    d.cost = reporter.evaluate(d.design.apply(rep.params), d.design.branch, label);
    d.feasible = d.cost.ok && std::max(d.cost.peak_roll / roll_ref - 1.0, d.cost.violation) <= 0.0;
  };
  finish(rep.optimised_benchmark, "optimised physical benchmark", bench_out, rep.benchmark.network);
  finish(rep.realised, "realised", real_out, network.to_string());
  rep.realised.adjustments = init.adjustments;
  rep.improvement_pct = 100.0 * (rep.optimised_benchmark.cost.J - rep.realised.cost.J) /
                        rep.optimised_benchmark.cost.J;

  // 4. Assessment.
  t = Clock::now();
  if (options.assess) {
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
  rep.seconds_assessment = seconds_since(t);
  rep.seconds = seconds_since(start);
  return rep;
}

nlohmann::json PhysicalStageReport::to_json() const {
  nlohmann::json j;
  j["benchmark"] = design_json(benchmark);
  j["optimised_benchmark"] = design_json(optimised_benchmark);
  j["realised"] = design_json(realised);
  j["realised"]["improvement_vs_optimised_benchmark_pct"] = improvement_pct;
  j["realised"]["start"] = design_json(realised_start);
  j["realised"]["start"]["linear_values"] = linear_values;
  nlohmann::json lin = nlohmann::json::object();
  for (const auto& [k, v] : linearised_values(realised.design, params)) lin[k] = v;
  j["realised"]["linearised_values"] = lin;
  j["orifice_fit"] = {{"accumulator_inlet", sizing.accumulator_inlet.to_json()},
                      {"branch_flow_history", sizing.branch_flow_history},
                      {"iterations", sizing.iterations},
                      {"converged", sizing.converged}};
  if (params.valve_model == ValveModel::kOrifice) {
    j["orifice_fit"]["upper_valve"] = sizing.upper_valve.to_json();
    j["orifice_fit"]["lower_valve"] = sizing.lower_valve.to_json();
  }
  nlohmann::json fixed = nlohmann::json::object();
  for (const auto& e : params.table())
    fixed[e.name] = {{"value", e.value}, {"unit", e.unit}, {"description", e.description}};
  fixed["valve_model"] = to_string(params.valve_model);
  j["fixed_parameters"] = fixed;
  nlohmann::json assess = nlohmann::json::array();
  for (const auto& a : assessment) {
    nlohmann::json r = {{"design", a.design}, {"excitation", a.excitation}, {"flags", a.flags}};
    for (int i = 0; i < kNumOutputs; ++i)
      r["peak_abs"][kPhysicalOutputNames[static_cast<std::size_t>(i)]] =
          a.run.peak_abs[static_cast<std::size_t>(i)];
    for (int i : {kOutZddS, kOutFtR, kOutFtL, kOutDeltaR})
      r["rms"][kPhysicalOutputNames[static_cast<std::size_t>(i)]] =
          a.run.rms[static_cast<std::size_t>(i)];
    r["solver"] = {{"steps", a.run.stats.steps},
                   {"rhs_evaluations", a.run.stats.rhs_evaluations},
                   {"seconds", a.run.seconds}};
    assess.push_back(r);
  }
  j["assessment"] = assess;
  j["timing"] = {{"total_s", seconds},
                 {"sizing_s", seconds_sizing},
                 {"optimisation_s", seconds_optimisation},
                 {"assessment_s", seconds_assessment},
                 {"benchmark_cost_evaluation_s", benchmark.cost.seconds}};
  return j;
}

std::string PhysicalStageReport::table() const {
  std::ostringstream os;
  const double J_ob = optimised_benchmark.cost.J;
  auto row = [&](const StageDesign& d) {
    char buf[256];
    const double pct = 100.0 * (J_ob - d.cost.J) / J_ob;
    std::snprintf(buf, sizeof buf, "%-30s %-14s %10.1f %9.2f %9.3f  %s\n", d.label.c_str(),
                  d.network.c_str(), d.cost.J, pct, d.cost.peak_roll * kRadToDeg,
                  d.feasible ? "yes" : "NO");
    os << buf << "    " << parameter_text(d.design) << "\n";
    for (const auto& f : d.cost.flags) os << "    flag: " << f << "\n";
  };
  char head[256];
  std::snprintf(head, sizeof head, "%-30s %-14s %10s %9s %9s  %s\n", "design", "network", "J (N)",
                "dJ (%)", "roll (deg)", "feasible");
  os << head;
  row(benchmark);
  row(optimised_benchmark);
  row(realised);
  os << "dJ: improvement over the optimised physical benchmark; roll limit = physical benchmark's "
     << format_number(benchmark.cost.peak_roll * kRadToDeg) << " deg\n";
  return os.str();
}

std::vector<PlotFiles> write_stage_plots(const PhysicalStageReport& rep,
                                         const std::filesystem::path& dir) {
  std::vector<PlotFiles> out;
  out.push_back(write_fit_plot(rep.sizing.accumulator_inlet, rep.params, dir));
  if (rep.params.valve_model == ValveModel::kOrifice) {
    out.push_back(write_fit_plot(rep.sizing.upper_valve, rep.params, dir));
    out.push_back(write_fit_plot(rep.sizing.lower_valve, rep.params, dir));
  }
  if (rep.assessment.empty()) return out;
  auto series = [&](const std::string& excitation, int output, double scale) {
    std::vector<PlotSeries> s;
    for (const auto& a : rep.assessment) {
      if (a.excitation != excitation) continue;
      PlotSeries p{a.design, a.run.time, {}, "lines"};
      p.y.reserve(a.run.time.size());
      for (Eigen::Index k = 0; k < a.run.outputs.rows(); ++k)
        p.y.push_back(scale * a.run.outputs(k, output));
      s.push_back(std::move(p));
    }
    return s;
  };
  out.push_back(write_plot(dir, "physical_cost", "Cost and constraint responses (physical model)",
                           {{"(a) total right suspension force F_R, single-wheel bump", "time (s)",
                             "F_R (N)", series("bump", kOutFR, 1.0)},
                            {"(b) sprung-mass roll angle, fishhook", "time (s)", "theta (deg)",
                             series("fishhook", kOutTheta, kRadToDeg)}}));
  out.push_back(write_plot(dir, "physical_bump", "Single-wheel bump (physical model)",
                           {{"(a) right suspension travel (compression +)", "time (s)",
                             "Delta_R (mm)", series("bump", kOutDeltaR, 1e3)},
                            {"(b) right tyre-contact force (dynamic)", "time (s)", "F_tR (N)",
                             series("bump", kOutFtR, 1.0)}}));
  out.push_back(write_plot(dir, "physical_fishhook", "Fishhook (physical model)",
                           {{"(c) right suspension travel (compression +)", "time (s)",
                             "Delta_R (mm)", series("fishhook", kOutDeltaR, 1e3)},
                            {"(d) right tyre-contact force (dynamic)", "time (s)", "F_tR (N)",
                             series("fishhook", kOutFtR, 1.0)}}));
  out.push_back(write_plot(dir, "physical_rough_road", "ISO 8608 rough road (physical model)",
                           {{"(e) central body vertical acceleration", "time (s)", "zdd_s (m/s^2)",
                             series("rough_road", kOutZddS, 1.0)},
                            {"(f) right tyre-contact force (dynamic)", "time (s)", "F_tR (N)",
                             series("rough_road", kOutFtR, 1.0)}}));
  return out;
}

}  // namespace hisnet::physical
