#include "study/job_runner.h"

#include <algorithm>
#include <mutex>
#include <thread>

#include "study/job_dependencies.h"

namespace hisnet::study {

JobRunSummary run_jobs(const std::vector<StudyJob>& jobs, int threads, ResultStore* store,
                       const JobCallbacks& callbacks) {
  JobRunSummary summary;
  summary.reused.assign(jobs.size(), 0);
  std::mutex mutex;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (!store) break;
    const auto record = store->find(jobs[k].config_hash);
    if (record && callbacks.reuse && callbacks.reuse(k, *record)) {
      summary.reused[k] = 1;
      ++summary.reused_count;
      if (callbacks.finished) callbacks.finished(k, true);
    }
  }
  const int left = static_cast<int>(jobs.size()) - summary.reused_count;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  summary.threads = std::clamp(threads > 0 ? threads : cores, 1, std::max(1, left));
  std::vector<std::vector<std::size_t>> deps(jobs.size());
  std::vector<double> weights(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    deps[k] = jobs[k].depends_on;
    weights[k] = summary.reused[k] ? 0.0 : jobs[k].weight;  // a reused job costs nothing
  }
  run_with_dependencies(
      jobs.size(), deps, summary.threads,
      [&](std::size_t k) {
        if (summary.reused[k]) return;
        const nlohmann::ordered_json record = callbacks.compute(k);
        if (store) store->append(record);
        std::lock_guard<std::mutex> lock(mutex);
        if (callbacks.finished) callbacks.finished(k, false);
      },
      weights);
  return summary;
}

}  // namespace hisnet::study
