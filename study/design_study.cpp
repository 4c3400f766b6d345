// The study driver of design_study.h: the benchmark as reference, the optimised benchmark and
// every candidate as jobs of the job runner (job_runner.h), simpler candidates first (the limit
// lattice), family members after their representative. docs/DESIGN.md explains the choices.
#include "study/design_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "study/config_hash.h"
#include "study/distributed.h"
#include "study/job_dependencies.h"
#include "study/job_runner.h"
#include "study/study_job.h"

namespace hisnet::study {

using runtime::ModelError;
using runtime::OptionError;
using namespace detail;
using optimization::PointCost;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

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
  // A full-car host's port model runs on the full car only, a half-car host's on the half car
  // only (docs/MODEL.md §3.9); on the full car the benchmark and every candidate are of one car
  // (all in the built-in layout, or all in one host), so the references are the candidates'.
  const auto check_car = [&](const runtime::NetworkModel& m, const std::string& id) {
    if (m.is_port_model() && m.is_full_car_host_model() != options.full_car.has_value()) {
      if (options.full_car) {
        throw OptionError("candidate " + id +
                          " sits in a half-car host's pipelines (a port model): the full car "
                          "takes networks at its accumulator branches or in a full-car host, "
                          "whose ports are the corner chambers");
      }
      throw OptionError("candidate " + id +
                        " sits in a full-car host's pipelines (its ports are the corner "
                        "chambers): it needs the full car (full_car options, --vehicle-model "
                        "full-car)");
    }
    if (options.full_car && m.is_available() &&
        m.is_full_car_host_model() != benchmark.is_full_car_host_model()) {
      throw OptionError(
          "candidate " + id +
          (m.is_port_model() ? " sits in a full-car host" : " sits in the built-in layout") +
          " but the benchmark " +
          (benchmark.is_port_model() ? "in a full-car host" : "in the built-in layout") +
          ": the references would be another car's");
    }
  };
  check_car(benchmark, "benchmark");
  for (const DesignCandidate& c : candidates) check_car(c.model, c.report_id());
}

// The study's evaluator: the half car's, or with the full car's (DesignOptions::full_car).
optimization::DesignEvaluator design_evaluator(const runtime::VehicleParameters& vehicle,
                                               const DesignOptions& options) {
  if (options.full_car) return {vehicle, options.cost, *options.full_car};
  return {vehicle, options.cost};
}

CandidateResult benchmark_result(const runtime::NetworkModel& benchmark,
                                 const runtime::VehicleParameters& vehicle,
                                 const std::vector<double>& bound, const PointCost& bc,
                                 const References& ref) {
  CandidateResult b;
  b.id = "benchmark";
  b.network = benchmark.expr();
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

// One model per family mark: the candidate with the family's id, else its first member; an
// unavailable model (runtime::NetworkModel::unavailable) only when no member has another. A
// family without any available model takes no part in the separation (without_model).
FamilySeparation family_separation(const std::vector<DesignCandidate>& candidates) {
  std::vector<std::string> ids;
  std::vector<const runtime::NetworkModel*> models;
  for (const DesignCandidate& c : candidates) {
    if (c.family.empty()) continue;
    const auto seen = std::find(ids.begin(), ids.end(), c.family);
    if (seen == ids.end()) {
      ids.push_back(c.family);
      models.push_back(&c.model);
      continue;
    }
    const runtime::NetworkModel*& chosen = models[static_cast<std::size_t>(seen - ids.begin())];
    const bool representative = c.report_id() == c.family;
    if (c.model.is_available() && (representative || !chosen->is_available())) chosen = &c.model;
  }
  std::vector<std::string> without_model;
  for (std::size_t i = models.size(); i-- > 0;) {
    if (models[i]->is_available()) continue;
    without_model.insert(without_model.begin(), ids[i]);
    models.erase(models.begin() + static_cast<std::ptrdiff_t>(i));
    ids.erase(ids.begin() + static_cast<std::ptrdiff_t>(i));
  }
  FamilySeparation out = separate_families(models, ids);
  out.without_model = std::move(without_model);
  return out;
}

// Jobs: the optimised benchmark (job 0), then every candidate (job i + 1); a member whose
// family's representative (the candidate with the family's id) is in the study realises its
// optimum (docs/DESIGN.md, "Families").
std::vector<Job> make_jobs(const runtime::NetworkModel& benchmark,
                           const std::vector<DesignCandidate>& candidates, DesignReport& report) {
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
  for (std::size_t k = 1; k < jobs.size(); ++k) {
    if (jobs[k].family.empty() || jobs[k].family == jobs[k].id) continue;
    for (std::size_t r = 1; r < jobs.size(); ++r) {
      if (jobs[r].id == jobs[k].family && jobs[r].family == jobs[k].family) {
        jobs[k].family_source = r;
      }
    }
  }
  return jobs;
}

// The runner's view of the jobs: dependencies and config hashes, in dependency order (a job's
// hash covers those of the results it starts from).
std::vector<StudyJob> study_jobs(const std::vector<Job>& jobs,
                                 const runtime::VehicleParameters& vehicle,
                                 const DesignOptions& options) {
  std::vector<StudyJob> out(jobs.size());
  std::vector<std::vector<std::size_t>> deps(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    out[k].id = jobs[k].id;
    // A start set costs about 300 + 250 evaluations per variable (DesignOptions).
    out[k].weight = 300.0 + 250.0 * static_cast<double>(jobs[k].model->parameters().size());
    for (const LimitLink& l : jobs[k].limits) out[k].depends_on.push_back(l.candidate);
    if (jobs[k].family_source) out[k].depends_on.push_back(*jobs[k].family_source);
    deps[k] = out[k].depends_on;
  }
  run_with_dependencies(jobs.size(), deps, 1, [&](std::size_t k) {
    std::vector<std::string> from;
    for (const LimitLink& l : jobs[k].limits) from.push_back(out[l.candidate].config_hash);
    if (jobs[k].family_source) from.push_back("family:" + out[*jobs[k].family_source].config_hash);
    out[k].config_hash =
        config_hash(vehicle, options, *jobs[k].model, jobs[k].role, jobs[k].id, from);
  });
  return out;
}

// Per job: it depends (directly or through others) on a job whose stored record is a failure,
// so its own stored record was computed without that result and is recomputed too.
std::vector<char> after_stored_failure(const std::vector<StudyJob>& specs,
                                       const ResultStore* store) {
  std::vector<char> failed(specs.size(), 0), retry(specs.size(), 0);
  if (!store) return retry;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const auto record = store->find(specs[k].config_hash);
    failed[k] = record && record->value("status", "") == "failed";
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      if (retry[k]) continue;
      for (std::size_t d : specs[k].depends_on) {
        if (failed[d] || retry[d]) retry[k] = changed = true;
      }
    }
  }
  return retry;
}

// The benchmark as is: the references of the cost and of the constraint.
References evaluate_benchmark(const runtime::NetworkModel& benchmark,
                              const runtime::VehicleParameters& vehicle,
                              const DesignOptions& options,
                              const optimization::DesignEvaluator& evaluator,
                              DesignReport& report) {
  runtime::ChannelWorkspace workspace;
  const std::vector<double> bound = benchmark.bind(vehicle, {});
  const optimization::PointCost bc = optimization::evaluate_point(
      benchmark, vehicle, evaluator, bound, workspace, options.max_pole_magnitude);
  if (!bc.ok || !(bc.J > 0) || !(bc.peak_roll > 0)) {
    throw ModelError("the benchmark (R_a = " + runtime::format_number(vehicle.R_a) +
                     " Pa s/m^3, C_A = " + runtime::format_number(vehicle.C_A) +
                     " m^3/Pa) cannot be the reference: " +
                     (bc.ok ? "J = " + runtime::format_number(bc.J) + ", peak roll = " +
                                  runtime::format_number(bc.peak_roll) + " rad (both must be > 0)"
                            : bc.message));
  }
  References ref{bc.J, bc.peak_roll, {}};
  if (bc.full_car) {
    if (!(bc.peak_pitch > 0) || !(bc.warp > 0)) {
      throw ModelError("the benchmark cannot be the full car's reference: peak pitch = " +
                       runtime::format_number(bc.peak_pitch) + " rad, warp stiffness = " +
                       runtime::format_number(bc.warp) + " N/m (both must be > 0)");
    }
    ref.full_car = {bc.peak_pitch, bc.warp * options.full_car->warp_limit};
  }
  report.theta_ref_deg = ref.theta * kRadToDeg;
  report.benchmark = benchmark_result(benchmark, vehicle, bound, bc, ref);
  return ref;
}

}  // namespace

DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<DesignCandidate>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        ResultStore* store, const ProgressFunction& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  vehicle.validate();
  check_candidates(benchmark, candidates, options);
  if (store && store->format() != kDesignResultFormat) {
    throw OptionError("result store '" + store->path() + "' holds format '" + store->format() +
                      "', not the design study's '" + kDesignResultFormat + "'");
  }

  DesignReport report;
  report.vehicle = vehicle;
  report.options = options;
  const optimization::DesignEvaluator evaluator = design_evaluator(vehicle, options);
  const StudyContext ctx{vehicle, options, evaluator,
                         evaluate_benchmark(benchmark, vehicle, options, evaluator, report)};
  const std::vector<Job> jobs = make_jobs(benchmark, candidates, report);
  const std::vector<StudyJob> specs = study_jobs(jobs, vehicle, options);

  int done = 0;
  const int total = static_cast<int>(jobs.size());
  JobCallbacks callbacks;
  auto take = [&](std::size_t k, const nlohmann::json& record, bool reused) {
    CandidateResult stored = CandidateResult::from_json(record);
    if (stored.id != jobs[k].id) return false;
    *jobs[k].out = std::move(stored);
    jobs[k].out->reused = reused;
    jobs[k].out->family = jobs[k].family;
    return true;
  };
  // A stored failure is not reused: the rerun retries the candidate, and every job that
  // started without its result (docs/DESIGN.md, "A candidate that fails").
  const std::vector<char> retry = after_stored_failure(specs, store);
  callbacks.reuse = [&](std::size_t k, const nlohmann::json& record) {
    return !retry[k] && record.value("status", "") != "failed" && take(k, record, true);
  };
  // A result computed on another rank (distributed.h), failed or not: its exact record.
  callbacks.adopt = [&](std::size_t k, const nlohmann::json& record) {
    return take(k, record, false);
  };
  callbacks.compute = [&](std::size_t k) {
    *jobs[k].out = run_job_or_failure(jobs[k], jobs, ctx, specs[k].config_hash);
    return jobs[k].out->to_json();
  };
  callbacks.finished = [&](std::size_t k, bool) {
    ++done;
    if (progress) progress({done, total, jobs[k].out});
  };
  const JobRunSummary run = distributed::size() > 1
                                ? distributed::run_jobs(specs, options.threads, store, callbacks)
                                : run_jobs(specs, options.threads, store, callbacks);
  report.reused = run.reused_count;
  report.threads = run.threads;
  rank(report, ctx.ref.J);
  report.family_separation = family_separation(candidates);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

DesignReport optimise_candidate(const runtime::NetworkModel& benchmark,
                                const DesignCandidate& candidate,
                                const runtime::VehicleParameters& vehicle,
                                const DesignOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  vehicle.validate();
  if (!candidate.limits.empty()) {
    throw OptionError("optimise_candidate: candidate " + candidate.report_id() +
                      " has limit links, which need the simpler candidates' study (run_design)");
  }
  check_candidates(benchmark, {candidate}, options);
  DesignReport report;
  report.vehicle = vehicle;
  report.options = options;
  const optimization::DesignEvaluator evaluator = design_evaluator(vehicle, options);
  const StudyContext ctx{vehicle, options, evaluator,
                         evaluate_benchmark(benchmark, vehicle, options, evaluator, report)};
  report.candidates.resize(1);
  const std::vector<Job> jobs{{&candidate.model,
                               "candidate",
                               candidate.report_id(),
                               candidate.family,
                               &report.candidates[0],
                               {},
                               std::nullopt}};
  report.candidates[0] =
      run_job(jobs[0], jobs, ctx,
              config_hash(vehicle, options, candidate.model, "candidate", candidate.report_id()));
  report.threads = 1;
  rank(report, ctx.ref.J);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<runtime::NetworkModel>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        ResultStore* store, const ProgressFunction& progress,
                        const std::vector<std::string>& families) {
  if (!families.empty() && families.size() != candidates.size()) {
    throw OptionError("run_design: " + std::to_string(families.size()) + " family marks for " +
                      std::to_string(candidates.size()) + " candidates");
  }
  std::vector<DesignCandidate> list;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    list.push_back({candidates[i], "", families.empty() ? "" : families[i], {}});
  }
  return run_design(benchmark, list, vehicle, options, store, progress);
}

std::size_t realising_candidate(const DesignReport& report, std::size_t i) {
  for (std::size_t hops = 0; hops <= report.candidates.size(); ++hops) {
    const CandidateResult& c = report.candidates.at(i);
    if (!c.at_limit) return i;
    std::size_t next = report.candidates.size();
    for (std::size_t k = 0; k < report.candidates.size(); ++k) {
      if (report.candidates[k].id == c.reduces_to) next = k;
    }
    if (next == report.candidates.size()) {
      throw ModelError("result of " + c.id + " reduces to " + c.reduces_to +
                       ", which is not a candidate of the study");
    }
    i = next;
  }
  throw ModelError("results reduce to each other in a cycle");
}

}  // namespace hisnet::study
