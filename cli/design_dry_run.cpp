#include "cli/design_dry_run.h"

#include <fmt/format.h>
#include <algorithm>
#include <numeric>
#include <set>
#include <thread>

#include "cli/design_candidates.h"
#include "cli/host_placement.h"
#include "cli/model_provider.h"
#include "runtime/models/network_model.h"
#include "study/candidate_result.h"
#include "study/design_study.h"
#include "study/record_checks.h"
#include "study/result_store.h"
#include "support/cpu_time.h"

namespace hisnet::cli {

namespace {

struct Listed {
  std::vector<study::DesignCandidate> given;  // --network: the models themselves
  std::vector<EnumeratedNetwork> enumerated;  // --elements: the networks, no models yet
};

std::size_t candidate_count(const Listed& l) {
  return l.given.empty() ? l.enumerated.size() : l.given.size();
}

// The candidate `i` as a model of its own (no limits, no family): what the sample optimises,
// the model the study would build (a port model at a host's sites, as candidate_models does).
study::DesignCandidate sample_candidate(const Listed& l, std::size_t i, const DesignRequest& q) {
  if (!l.given.empty()) return {l.given[i].model, l.given[i].id, "", {}};
  const EnumeratedNetwork& e = l.enumerated[i];
  if (const HostPlacement placement = q.placement(); placement.needs_port_model()) {
    return {port_network_model(placement, &e.network, e.id), e.id, "", {}};
  }
  return {model_provider().model(e.network, e.id), e.id, "", {}};
}

// Report ids with a verified record in OUT/runs.jsonl (none with --fresh, which deletes them).
std::set<std::string> stored_ids(const DesignRequest& q) {
  std::set<std::string> ids;
  if (q.fresh) return ids;
  const auto path = (q.out / "runs.jsonl").string();
  for (const auto& r : study::ResultStore::read_verified(path, study::kDesignResultFormat,
                                                         study::design_record_problem)) {
    if (r.contains("id") && r["id"].is_string()) ids.insert(r["id"].get<std::string>());
  }
  return ids;
}

}  // namespace

double job_weight(std::size_t variables) { return 300.0 + 250.0 * static_cast<double>(variables); }

std::vector<std::size_t> sample_indices(const std::vector<std::size_t>& variables,
                                        const std::vector<char>& representative,
                                        std::size_t count) {
  std::vector<std::size_t> pool;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (representative[i]) pool.push_back(i);
  }
  std::stable_sort(pool.begin(), pool.end(),
                   [&](std::size_t a, std::size_t b) { return variables[a] < variables[b]; });
  std::vector<std::size_t> out;
  if (pool.empty() || count == 0) return out;
  const std::size_t n = std::min(count, pool.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t at = n == 1 ? 0 : k * (pool.size() - 1) / (n - 1);
    if (std::find(out.begin(), out.end(), pool[at]) == out.end()) out.push_back(pool[at]);
  }
  return out;
}

DryRunEstimate dry_run_design(const DesignRequest& q, std::size_t samples) {
  DryRunEstimate d;
  Listed l;
  if (!q.networks.empty()) {
    l.given = candidate_models(q);
    d.elements = "--network";
  } else {
    l.enumerated = chosen_networks(q);
    d.elements = q.elements;
  }
  d.candidates = candidate_count(l);
  std::vector<std::size_t> variables(d.candidates);
  std::vector<char> representative(d.candidates, 1);
  std::set<std::string> families;
  std::vector<SpNetwork> networks;
  for (std::size_t i = 0; i < d.candidates; ++i) {
    if (!l.given.empty()) {
      variables[i] = l.given[i].model.parameters().size();
      continue;
    }
    const EnumeratedNetwork& e = l.enumerated[i];
    variables[i] = static_cast<std::size_t>(e.content.R + e.content.I + e.content.C) + 1;  // C_A
    families.insert(e.family_id);
    // A member whose representative is in the study realises its optimum (about free).
    const bool rep_in =
        std::any_of(l.enumerated.begin(), l.enumerated.end(),
                    [&](const EnumeratedNetwork& x) { return x.id == e.family_id; });
    representative[i] = e.id == e.family_id || !rep_in;
    networks.push_back(e.network);
  }
  // Candidates already in OUT/runs.jsonl cost nothing when the study reuses them: the estimate
  // covers the others. (Reuse also needs the same settings: the config hash, which a dry run
  // does not recompute; a changed setting makes the stored results stale.)
  const std::set<std::string> ids = stored_ids(q);
  std::vector<char> stored(d.candidates, 0);
  for (std::size_t i = 0; i < d.candidates; ++i) {
    const std::string& id = l.given.empty() ? l.enumerated[i].id : l.given[i].report_id();
    stored[i] = ids.count(id) ? 1 : 0;
  }
  d.stored = static_cast<std::size_t>(std::count(stored.begin(), stored.end(), 1));
  d.benchmark_stored = ids.count("optimised_benchmark") > 0;
  d.families = families.size();
  d.members = static_cast<std::size_t>(std::count(representative.begin(), representative.end(), 0));
  d.models_to_compile = count_models_to_compile(networks);
  const runtime::NetworkModel bench = benchmark_model(q);
  d.weight = d.weight_without_members =
      d.benchmark_stored ? 0.0 : job_weight(bench.parameters().size());  // opt. bench.
  std::vector<char> to_sample = representative;
  for (std::size_t i = 0; i < d.candidates; ++i) {
    if (stored[i]) {
      to_sample[i] = 0;
      continue;
    }
    d.weight += job_weight(variables[i]);
    if (representative[i]) d.weight_without_members += job_weight(variables[i]);
  }
  for (std::size_t i : sample_indices(variables, to_sample, samples)) {
    const study::DesignCandidate c = sample_candidate(l, i, q);
    const double t0 = support::thread_cpu_seconds();
    (void)study::optimise_candidate(bench, c, q.settings.vehicle, q.options);
    d.samples.push_back({c.report_id(), variables[i], support::thread_cpu_seconds() - t0});
  }
  std::vector<double> rates;
  for (const DryRunSample& s : d.samples) rates.push_back(s.cpu_seconds / job_weight(s.variables));
  if (!rates.empty()) {
    d.rate = std::accumulate(rates.begin(), rates.end(), 0.0) / static_cast<double>(rates.size());
    d.rate_low = *std::min_element(rates.begin(), rates.end());
    d.rate_high = *std::max_element(rates.begin(), rates.end());
  }
  d.cpu_seconds = d.rate * d.weight;
  d.cpu_low = d.rate_low * d.weight_without_members;
  d.cpu_high = d.rate_high * d.weight;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  d.threads = q.options.threads > 0 ? q.options.threads : cores;
  return d;
}

nlohmann::ordered_json DryRunEstimate::to_json() const {
  nlohmann::ordered_json s = nlohmann::ordered_json::array();
  for (const DryRunSample& x : samples) {
    s.push_back({{"id", x.id}, {"variables", x.variables}, {"cpu_seconds", x.cpu_seconds}});
  }
  return {{"dry_run", true},
          {"elements", elements},
          {"candidates", candidates},
          {"families", families},
          {"family_members", members},
          {"stored", stored},
          {"optimised_benchmark_stored", benchmark_stored},
          {"models_to_compile", models_to_compile},
          {"samples", s},
          {"model",
           "cpu = rate * sum over jobs of (300 + 250 * variables); low: the smallest rate "
           "without the family members, high: the largest rate with them"},
          {"rate_cpu_seconds_per_unit", {rate, rate_low, rate_high}},
          {"weight", weight},
          {"weight_without_family_members", weight_without_members},
          {"cpu_seconds", {{"estimate", cpu_seconds}, {"low", cpu_low}, {"high", cpu_high}}},
          {"threads", threads},
          {"wall_seconds_estimate", cpu_seconds / threads}};
}

std::string DryRunEstimate::to_text() const {
  std::string t = fmt::format("dry run of {}: {} candidates", elements, candidates);
  if (families > 0) {
    t += fmt::format(
        " in {} families ({} are family members, which realise their representative's "
        "optimum when they can and are optimised on their own otherwise)",
        families, members);
  }
  t += fmt::format("\nmodels to compile: {} (the others are built in or in the JIT cache)\n",
                   models_to_compile);
  if (stored > 0 || benchmark_stored) {
    t += fmt::format(
        "stored in runs.jsonl: {} of {} candidates{}; the study reuses them when its settings "
        "match, so the estimate below covers the other {}\n",
        stored, candidates, benchmark_stored ? " and the optimised benchmark" : "",
        candidates - stored);
  }
  if (samples.empty()) {
    return t +
           (stored == candidates && candidates > 0 ? "estimate: nothing left to optimise\n"
                                                   : "estimate: none (no candidate to sample)\n") +
           "nothing written\n";
  }
  t += fmt::format("sampled {} candidates, optimised with these settings (CPU time):",
                   samples.size());
  for (const DryRunSample& s : samples) {
    t += fmt::format(" {} ({} variables) {:.2f} s;", s.id, s.variables, s.cpu_seconds);
  }
  t.back() = '\n';
  t += fmt::format(
      "model: CPU time of a job = rate x (300 + 250 x its variables), rate {:.3g} s per unit "
      "(samples {:.3g} to {:.3g}); {:.0f} units over the optimised benchmark and every "
      "candidate ({:.0f} if the {} family members all realise their representative's "
      "optimum)\n",
      rate, rate_low, rate_high, weight, weight_without_members, members);
  t += fmt::format(
      "estimate: {:.0f} s of CPU (range {:.0f} to {:.0f} s), about {:.0f} s wall on {} "
      "thread{}; with mpirun, divide by the ranks x threads (plus compiling the models above)\n",
      cpu_seconds, cpu_low, cpu_high, cpu_seconds / threads, threads, threads == 1 ? "" : "s");
  return t + "nothing written (no output folder, no runs.jsonl)\n";
}

}  // namespace hisnet::cli
