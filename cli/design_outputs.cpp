#include "cli/design_outputs.h"

#include <fmt/format.h>

#include <optional>

#include "cli/report/atomic_file.h"
#include "cli/report/design_mat.h"
#include "cli/report/mat_file.h"
#include "enumeration/complexity.h"
#include "enumeration/placement.h"
#include "runtime/optimization/full_car_design_evaluator.h"

namespace hisnet::cli {

using study::CandidateResult;

DesignOutputs::DesignOutputs(const DesignRequest& request, const study::DesignReport& report)
    : request_(request), report_(report) {
  report::StudyContext& ctx = context_;
  ctx.elements = request.networks.empty()
                     ? parse_complexity(request.elements, "--elements").to_string()
                     : "the networks given with --network";
  ctx.host = request.host;
  if (!request.replace.empty()) ctx.sites = parse_element_list(request.replace, "--replace");
  ctx.out_dir = request.out.string();
  if (report.best) {
    const CandidateResult& b = report.candidates[*report.best];
    const std::size_t k = study::realising_candidate(report, *report.best);
    ctx.best_trace_label =
        "best: " + b.id + " " + b.network +
        (k != *report.best ? " (= " + report.candidates[k].id + ")" : std::string());
  }
  ctx.files = {"report.json", "report.md", "runs.jsonl"};
}

void DesignOutputs::write() const {
  report::write_file_atomically(request_.out / "report.json", json().dump(2) + "\n");
  std::string markdown = report::report_markdown(report_, context_);
  if (physical_ && physical_->contains("summary") && (*physical_)["summary"].is_string()) {
    markdown += "\n## Physical stage (docs/MODEL.md §9)\n\n```\n" +
                (*physical_)["summary"].get<std::string>() + "```\n";
  } else if (physical_ && physical_->contains("error")) {
    markdown += "\n## Physical stage\n\nfailed: " + (*physical_)["error"].dump() + "\n";
  }
  report::write_file_atomically(request_.out / "report.md", markdown);
}

void DesignOutputs::add_plots(const runtime::NetworkModel& bench,
                              const std::vector<study::DesignCandidate>& cands) {
  const study::DesignReport& r = report_;
  const runtime::VehicleParameters& vehicle = request_.settings.vehicle;
  const runtime::CostOptions& cost = request_.options.cost;
  // The half car's traces, or the full car's (its bump corner, fishhook and braking; the state
  // space the study's evaluator builds: a layout's or a full-car host's, docs/MODEL.md §5.8).
  std::optional<optimization::FullCarDesignEvaluator> full_car;
  if (request_.options.full_car) full_car.emplace(vehicle, cost, *request_.options.full_car);
  const auto trace = [&](const std::string& key, const std::string& label,
                         const runtime::NetworkModel& m, const std::vector<double>& bound) {
    if (!full_car) return report::simulate_trace(key, label, m, vehicle, bound, cost);
    const auto& o = full_car->options();
    return report::simulate_full_car_trace(key, label, full_car->state_space(m, vehicle, bound),
                                           full_car->car(), o.bump_corner, cost, o.braking);
  };
  std::vector<report::Trace> traces;
  traces.push_back(trace("benchmark", "benchmark", bench, study::bound_values(bench, r.benchmark)));
  if (r.optimised_benchmark.feasible) {
    traces.push_back(trace("optimised_benchmark", "optimised benchmark", bench,
                           study::bound_values(bench, r.optimised_benchmark)));
  }
  if (r.best) {
    // An optimum at a limit (an element at 0 or inf) is simulated as that simpler network.
    const std::size_t k = study::realising_candidate(r, *r.best);
    const runtime::NetworkModel& m = cands[k].model;
    traces.push_back(
        trace("best", context_.best_trace_label, m, study::bound_values(m, r.candidates[k])));
  }
  plots_ = report::write_traces_and_plots(request_.out, traces, request_.plots);
  context_.plot_note = plots_.note;
  for (const auto* list : {&plots_.csv, &plots_.scripts, &plots_.images}) {
    for (const auto& p : *list) context_.files.push_back(p.filename().string());
  }
}

void DesignOutputs::add_mat(const runtime::NetworkModel& benchmark,
                            const std::vector<study::DesignCandidate>& candidates) {
  report::MatFileWriter mat(request_.mat, "--mat");
  const runtime::VehicleParameters& vehicle = request_.settings.vehicle;
  // The state spaces the study evaluated: the half car's, or the full car's (docs/MODEL.md §5.8).
  std::optional<optimization::FullCarDesignEvaluator> full_car;
  if (request_.options.full_car) {
    full_car.emplace(vehicle, request_.options.cost, *request_.options.full_car);
  }
  const report::StateSpaceOf state_space = [&](const runtime::NetworkModel& m,
                                               const std::vector<double>& bound) {
    return full_car ? full_car->state_space(m, vehicle, bound) : m.state_space(vehicle, bound);
  };
  report::write_design_mat(mat, report_, benchmark, candidates, state_space);
  mat.commit();
  context_.files.push_back(request_.mat.string());
}

void DesignOutputs::set_physical(nlohmann::json physical) { physical_ = std::move(physical); }

nlohmann::ordered_json DesignOutputs::json() const {
  nlohmann::ordered_json j = report::report_json(report_, context_);
  if (physical_) j["physical"] = *physical_;
  return j;
}

std::string DesignOutputs::summary() const {
  const study::DesignReport& r = report_;
  std::string s = report::ranked_table(r);
  s += "\nwrote " + (request_.out / "report.json").string() + ", report.md, runs.jsonl, " +
       std::to_string(plots_.csv.size()) + " CSV, " + std::to_string(plots_.scripts.size()) +
       " gnuplot scripts, " + std::to_string(plots_.images.size()) + " images (" +
       std::to_string(r.reused) + " results reused, " + fmt::format("{:.1f}", r.seconds) +
       " s on " + std::to_string(r.threads) + (r.threads == 1 ? " thread)\n" : " threads)\n");
  if (!context_.plot_note.empty()) s += "note: " + context_.plot_note + "\n";
  return s;
}

}  // namespace hisnet::cli
