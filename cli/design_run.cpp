#include "cli/design_run.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/design_candidates.h"
#include "cli/design_outputs.h"
#include "cli/report/atomic_file.h"
#include "cli/report/mat_file.h"
#include "network/errors.h"
#include "runtime/models/network_model.h"
#include "study/design_study.h"
#include "study/distributed.h"
#include "study/record_checks.h"
#include "support/folder_lock.h"

namespace hisnet::cli {

namespace fs = std::filesystem;
using study::CandidateResult;
using study::DesignReport;

namespace {

// The study's progress on stderr: a bar with the rate and the time left on a terminal, else a
// plain line every 10 s (and at the end), e.g. in a batch job's log.
class Progress {
 public:
  Progress(bool terminal, bool quiet) : terminal_(terminal), quiet_(quiet) {}
  void update(const study::DesignProgress& p) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double elapsed = seconds(start_, now);
    std::string eta;
    if (p.done > 0 && p.done < p.total) {
      eta = fmt::format(", {:.0f} s left", elapsed / p.done * (p.total - p.done));
    }
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = p.total > 0 ? kWidth * p.done / p.total : kWidth;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      std::cerr << "\r[" << bar << "] " << p.done << "/" << p.total
                << fmt::format(" ({:.0f} s{})", elapsed, eta);
      if (p.last) std::cerr << "  " << p.last->id << (p.last->reused ? " (reused)" : "") << "     ";
      std::cerr << std::flush;
      if (p.done == p.total) std::cerr << "\n";
      return;
    }
    if (p.done < p.total && seconds(last_line_, now) < 10.0) return;
    last_line_ = now;
    std::cerr << fmt::format("progress: {}/{} done, {:.0f} s{}\n", p.done, p.total, elapsed, eta);
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }
  bool terminal_, quiet_;
  Clock::time_point start_ = Clock::now(), last_line_ = Clock::now();
};

}  // namespace

DesignReport run_network_stage(const DesignRequest& q, const runtime::NetworkModel& bench,
                               const std::vector<study::DesignCandidate>& cands) {
  const fs::path log_path = q.out / "runs.jsonl";
  if (q.fresh) fs::remove(log_path);
  study::ResultStore log(log_path.string(), study::kDesignResultFormat,
                         study::design_record_problem);
  if (log.skipped_lines() > 0 && !q.json) std::cerr << "note: " << log.rejected_note() << "\n";
  if (log.older_format_lines() > 0 && !q.json) {
    std::cerr << "note: " << log.older_format_lines() << " line(s) of " << log_path.string()
              << " come from an older result format and are recomputed (--fresh clears them)\n";
  }
  Progress progress(::isatty(STDERR_FILENO) == 1, q.json);
  return study::run_design(bench, cands, q.settings.vehicle, q.options, &log,
                           [&](const study::DesignProgress& p) { progress.update(p); });
}

namespace {

// Records the failure of an optional stage in report.json ("error") and throws an error of
// the same branch that says which stage failed and that the network stage's report stands.
[[noreturn]] void stage_failed(DesignOutputs& outputs, const std::string& stage,
                               const std::exception& e, bool user_error) {
  outputs.set_physical(nlohmann::json{{"error", e.what()}});
  outputs.write();
  const std::string what = "the " + stage + " failed (report.json and report.md hold the " +
                           "network stage's results): " + e.what();
  if (user_error) throw UserError(what);
  throw InternalError(what);
}

void run_physical(const DesignRequest& q, const DesignReport& r, const DesignStages& stages,
                  DesignOutputs& outputs) {
  try {
    if (!r.best) throw UserError("--physical: no feasible candidate to realise");
    // An optimum at a limit is realised as that simpler network.
    const CandidateResult& b = r.candidates[study::realising_candidate(r, *r.best)];
    PhysicalStageRequest request;
    request.network = b.network;
    request.linear_values = b.values;
    request.vehicle = q.settings.vehicle;
    request.params = q.physical.params;
    request.options = q.physical.options;
    request.out_dir = q.out;
    request.store_path = physical_store_path(q.out);
    request.quiet = q.json;
    if (q.fresh) fs::remove(request.store_path);
    if (!q.json) std::cerr << "physical stage: realising " << b.id << " (" << b.network << ")...\n";
    nlohmann::json physical = stages.physical(request);
    if (!q.json && physical.contains("summary") && physical["summary"].is_string()) {
      std::cout << "\nphysical stage (docs/MODEL.md §9):\n"
                << physical["summary"].get<std::string>() << std::flush;
    }
    outputs.set_physical(std::move(physical));
  } catch (const UserError& e) {
    stage_failed(outputs, "physical stage", e, true);
  } catch (const std::exception& e) {
    stage_failed(outputs, "physical stage", e, false);
  }
  outputs.write();
}

// A rank other than 0 under mpirun (study/distributed.h): the same candidates, its share of
// the jobs; rank 0 owns the output folder, the result store and the report.
void run_worker_rank(const DesignRequest& q) {
  std::vector<study::DesignCandidate> cands = candidate_models(q);
  attach_limits(cands);
  const runtime::NetworkModel bench = benchmark_model(q);
  (void)study::run_design(bench, cands, q.settings.vehicle, q.options, nullptr, {});
}

}  // namespace

std::optional<FolderStudy> run_study_in_folder(const DesignRequest& q) {
  std::vector<study::DesignCandidate> cands = candidate_models(q);
  attach_limits(cands);
  runtime::NetworkModel bench = benchmark_model(q);
  if (!study::distributed::is_coordinator()) {
    (void)study::run_design(bench, cands, q.settings.vehicle, q.options, nullptr, {});
    return std::nullopt;
  }
  report::ensure_writable_directory(q.out, "--out");
  std::string busy;
  std::optional<support::FolderLock> lock = support::FolderLock::try_lock(q.out, busy);
  if (!lock) throw UserError("--out " + q.out.string() + ": " + busy);
  DesignReport r = run_network_stage(q, bench, cands);
  return FolderStudy{std::move(cands), std::move(bench), std::move(r), std::move(*lock)};
}

void run_design_request(const DesignRequest& q, const DesignStages& stages) {
  q.validate();
  if (!study::distributed::is_coordinator()) return run_worker_rank(q);
  report::ensure_writable_directory(q.out, "--out");
  // One study per folder: a second one is refused at once (the lock goes with the process).
  std::string busy;
  const std::optional<support::FolderLock> lock = support::FolderLock::try_lock(q.out, busy);
  if (!lock) throw UserError("--out " + q.out.string() + ": " + busy);
  // --mat: a folder that cannot take the file fails now, not after the study (the trial
  // writer leaves nothing behind).
  if (!q.mat.empty()) report::MatFileWriter trial(q.mat, "--mat");
  std::vector<study::DesignCandidate> cands = candidate_models(q);
  attach_limits(cands);
  const runtime::NetworkModel bench = benchmark_model(q);
  const DesignReport r = run_network_stage(q, bench, cands);

  // The network stage's report first; each optional stage then adds to it.
  DesignOutputs outputs(q, r);
  outputs.write();
  outputs.add_plots(bench, cands);
  if (!q.mat.empty()) outputs.add_mat(bench, cands);
  outputs.write();
  if (!q.json) std::cout << outputs.summary() << std::flush;
  if (q.physical.enabled) run_physical(q, r, stages, outputs);
  if (q.json) std::cout << outputs.json().dump(2) << "\n";
}

}  // namespace hisnet::cli
