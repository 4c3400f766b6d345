// Pareto fronts of a finished study and their envelope (pareto_study.h).
#include "study/pareto_study.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "runtime/errors.h"
#include "runtime/optimization/point_cost.h"
#include "study/config_hash.h"
#include "study/design_record.h"
#include "study/job_runner.h"
#include "study/study_job.h"

namespace hisnet::study {

using runtime::ModelError;
using runtime::OptionError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One front to sweep: its model, the study's optimum it starts from, its role.
struct FrontJob {
  const runtime::NetworkModel* model;
  const CandidateResult* anchor;
  const DesignCandidate* candidate;  ///< nullptr for the optimised benchmark
};

std::string front_hash(const CandidateResult& anchor, const ParetoOptions& options,
                       const nlohmann::ordered_json& limit_fronts) {
  return hash_hex({{"format", kParetoFrontFormat},
                   {"anchor", anchor.config_hash},
                   {"id", anchor.id},
                   {"pareto", options.to_json()},
                   {"limit_fronts", limit_fronts}});
}

// A network contains each of its limits exactly (an element at 0 or inf), so at every roll limit
// its front is no worse than theirs: where a limit's (final) front is better, its point is this
// front's, as the study adopts a better limit (docs/DESIGN.md, "Limit lattice").
void adopt_better_limits(ParetoFront& front, const DesignCandidate& candidate,
                         const std::vector<std::optional<std::size_t>>& front_of,
                         const std::vector<ParetoFront>& fronts,
                         const std::vector<optimization::Variable>& vars) {
  for (std::size_t k = 0; k < front.points.size(); ++k) {
    FrontPoint& p = front.points[k];
    for (const LimitLink& link : candidate.limits) {
      if (link.candidate >= front_of.size() || !front_of[link.candidate]) continue;
      const ParetoFront& simpler = fronts[*front_of[link.candidate]];
      const FrontPoint& q = simpler.points.at(k);
      if (!q.feasible || !(q.J < (p.feasible ? p.J : kInf) * (1.0 - 1e-12))) continue;
      std::map<std::string, double> values;
      for (const optimization::Variable& v : vars) {
        if (v.name == link.element) {
          values[v.name] = link.to_upper ? kInf : 0.0;
          continue;
        }
        const auto n = link.names.find(v.name);
        const auto value = q.values.find(n == link.names.end() ? v.name : n->second);
        if (value != q.values.end()) values[v.name] = value->second;
      }
      const int spent = p.evaluations;
      p = q;
      p.values = std::move(values);
      p.evaluations = spent;
      p.source = "limit " + simpler.id;
    }
  }
}

}  // namespace

std::vector<EnvelopePoint> envelope_of(const std::vector<ParetoFront>& fronts) {
  std::vector<EnvelopePoint> out;
  if (fronts.empty()) return out;
  const std::size_t n = fronts.front().points.size();
  for (const ParetoFront& f : fronts) {
    bool same = f.points.size() == n;
    for (std::size_t k = 0; same && k < n; ++k) {
      same = f.points[k].roll_ratio == fronts.front().points[k].roll_ratio;
    }
    if (!same) {
      throw ModelError("the fronts of " + fronts.front().id + " and " + f.id +
                       " have different roll grids: an envelope needs one grid");
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    EnvelopePoint e;
    e.roll_ratio = fronts.front().points[k].roll_ratio;
    e.roll_limit = fronts.front().points[k].roll_limit;
    e.J = kInf;
    for (const ParetoFront& f : fronts) {
      const FrontPoint& p = f.points[k];
      if (p.feasible && p.J < e.J * (1 - 1e-9)) {
        e.J = p.J;
        e.owner = f.id;
      }
    }
    out.push_back(e);
  }
  return out;
}

std::vector<std::string> pareto_optimal_ids(const std::vector<EnvelopePoint>& envelope) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const EnvelopePoint& e : envelope) {
    if (!e.owner.empty() && seen.insert(e.owner).second) out.push_back(e.owner);
  }
  return out;
}

nlohmann::ordered_json ParetoReport::to_json() const {
  nlohmann::ordered_json fs = nlohmann::ordered_json::array();
  for (const ParetoFront& f : fronts) {
    nlohmann::ordered_json j = f.to_json();
    j.erase("format");
    j["reused"] = f.reused;
    fs.push_back(j);
  }
  nlohmann::ordered_json env = nlohmann::ordered_json::array();
  for (const EnvelopePoint& e : envelope) {
    env.push_back({{"roll_ratio", e.roll_ratio},
                   {"roll_limit_deg", e.roll_limit * 180.0 / M_PI},
                   {"J", finite_or_null(e.J)},
                   {"owner", e.owner}});
  }
  return {{"options", options.to_json()},
          {"objective", objective},
          {"objective_unit", objective_unit},
          {"load_case", load_case},
          {"benchmark", {{"J", ref.J}, {"peak_roll_deg", ref.theta * 180.0 / M_PI}}},
          {"pareto_optimal", pareto_optimal},
          {"envelope", env},
          {"fronts", fs},
          {"reused", reused},
          {"threads", threads},
          {"seconds", seconds}};
}

ParetoReport run_pareto(const DesignReport& design, const runtime::NetworkModel& benchmark,
                        const std::vector<DesignCandidate>& candidates,
                        const std::vector<std::size_t>& chosen, const ParetoOptions& options,
                        ResultStore* store, const ParetoProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  if (design.options.full_car) {
    throw OptionError(
        "run_pareto: the Pareto fronts are the half car's; the design study ran on "
        "the full car");
  }
  if (design.candidates.size() != candidates.size()) {
    throw OptionError("run_pareto: " + std::to_string(design.candidates.size()) + " results for " +
                      std::to_string(candidates.size()) + " candidates");
  }
  if (store && store->format() != kParetoFrontFormat) {
    throw OptionError("run_pareto: a result store of format " + store->format() + ", not " +
                      kParetoFrontFormat);
  }
  std::vector<FrontJob> fronts{{&benchmark, &design.optimised_benchmark, nullptr}};
  // front_of[i]: the front job of candidate i, or none.
  std::vector<std::optional<std::size_t>> front_of(candidates.size());
  for (const std::size_t i : chosen) {
    if (i >= candidates.size()) {
      throw OptionError("run_pareto: candidate index " + std::to_string(i) + " out of range");
    }
    if (front_of[i]) continue;
    front_of[i] = fronts.size();
    fronts.push_back({&candidates[i].model, &design.candidates[i], &candidates[i]});
  }

  const runtime::VehicleParameters& vehicle = design.vehicle;
  const DesignOptions& dopt = design.options;
  const optimization::DesignEvaluator evaluator(vehicle, dopt.cost);
  // The references exactly as the study took them: the benchmark evaluated as is.
  runtime::ChannelWorkspace workspace;
  const optimization::PointCost bc =
      optimization::evaluate_point(benchmark, vehicle, evaluator, benchmark.bind(vehicle, {}),
                                   workspace, dopt.max_pole_magnitude);
  if (!bc.ok) throw ModelError("the benchmark cannot be evaluated: " + bc.message);
  const ParetoReferences ref{bc.J, bc.peak_roll};
  const detail::StudyContext ctx{vehicle, dopt, evaluator, {bc.J, bc.peak_roll, {}}};

  ParetoReport report;
  report.options = options;
  report.objective = std::string(dopt.cost.norm == runtime::CostNorm::kPeak ? "peak |" : "RMS ") +
                     std::string(runtime::half_car::kOutputNames[dopt.cost.output]) +
                     (dopt.cost.norm == runtime::CostNorm::kPeak ? "|" : "");
  {
    namespace hc = runtime::half_car;
    const hc::Output o = dopt.cost.output;
    report.objective_unit = o == hc::kZddS                                         ? "m/s^2"
                            : o == hc::kZs || o == hc::kDeltaL || o == hc::kDeltaR ? "m"
                                                                                   : "N";
  }
  report.load_case = runtime::ride_case_description(dopt.cost);
  report.ref = ref;
  report.fronts.resize(fronts.size());
  std::vector<StudyJob> specs;
  // A front is compared with the fronts of the simpler networks it contains (the limit
  // lattice): those are swept first, and their hashes are in its own (a front stored when they
  // were not swept is another front).
  std::vector<std::vector<std::size_t>> deps(fronts.size());
  for (std::size_t k = 0; k < fronts.size(); ++k) {
    if (!fronts[k].candidate) continue;
    for (const LimitLink& link : fronts[k].candidate->limits) {
      if (link.candidate < front_of.size() && front_of[link.candidate]) {
        deps[k].push_back(*front_of[link.candidate]);
      }
    }
  }
  std::vector<std::string> hashes(fronts.size());
  const std::function<const std::string&(std::size_t)> hash_of =
      [&](std::size_t k) -> const std::string& {
    if (hashes[k].empty()) {
      nlohmann::ordered_json from = nlohmann::ordered_json::array();
      for (const std::size_t d : deps[k]) from.push_back(hash_of(d));
      hashes[k] = front_hash(*fronts[k].anchor, options, from);
    }
    return hashes[k];
  };
  for (std::size_t k = 0; k < fronts.size(); ++k) {
    specs.push_back({fronts[k].anchor->id, hash_of(k), deps[k],
                     1.0 + static_cast<double>(fronts[k].anchor->parameters.size())});
  }
  std::mutex mutex;
  int done = 0;
  JobCallbacks callbacks;
  callbacks.reuse = [&](std::size_t k, const nlohmann::json& record) {
    try {
      ParetoFront f = ParetoFront::from_json(record);
      if (f.id != fronts[k].anchor->id) return false;
      f.reused = true;
      report.fronts[k] = std::move(f);
      return true;
    } catch (const std::exception&) {
      return false;  // a record of another shape: recompute it
    }
  };
  callbacks.compute = [&](std::size_t k) {
    const FrontJob& f = fronts[k];
    const detail::Job job{f.model, f.anchor->role, f.anchor->id, "", nullptr, {}, std::nullopt};
    const std::vector<optimization::Variable> vars = detail::variables_of(job, ctx);
    ParetoFront front = sweep_front(*f.model, *f.anchor, vars, vehicle, dopt, evaluator, ref,
                                    options, candidate_seed(dopt.seed, f.model->signature()));
    if (f.candidate) adopt_better_limits(front, *f.candidate, front_of, report.fronts, vars);
    front.config_hash = specs[k].config_hash;
    report.fronts[k] = front;
    return front.to_json();
  };
  callbacks.finished = [&](std::size_t k, bool) {
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (progress) progress(done, static_cast<int>(fronts.size()), report.fronts[k]);
  };
  const JobRunSummary run = run_jobs(specs, dopt.threads, store, callbacks);
  report.reused = run.reused_count;
  report.threads = run.threads;
  report.envelope = envelope_of(report.fronts);
  report.pareto_optimal = pareto_optimal_ids(report.envelope);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace hisnet::study
