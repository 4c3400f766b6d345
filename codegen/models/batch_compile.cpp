#include "codegen/models/batch_compile.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "codegen/models/model_cache.h"
#include "network/errors.h"

namespace hisnet::codegen {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Compiles one batch and records each member with it; returns the library's path.
std::string compile_batch(const std::vector<const PendingBranch*>& members,
                          const ModelCompilerOptions& options) {
  runtime::jit::JitOptions jit = options.jit;
  jit.symbol_prefix = members.front()->record.symbol_prefix;  // every member has its own ABI
  const auto lib = runtime::jit::compile_and_load(batch_source(members), jit);
  if (!lib.ok()) {
    throw InternalError("cannot compile a batch of " + std::to_string(members.size()) +
                        " evaluators (the first: " + members.front()->what + "): " + lib.message());
  }
  for (const PendingBranch* m : members) {
    const std::string symbol = m->record.symbol_prefix + "branch";
    if (!lib.value().function(symbol).ok()) {
      throw InternalError("the batch library '" + lib.value().info().library_path + "' lacks " +
                          symbol + " (" + m->what + ")");
    }
    record_cached_evaluator(options.jit, m->key, m->record, lib.value());
  }
  return lib.value().info().library_path;
}

}  // namespace

std::string batch_source(const std::vector<const PendingBranch*>& members) {
  std::string text = "// hisnet batch library: " + std::to_string(members.size()) +
                     " on-demand evaluators in one translation unit (codegen/models/"
                     "batch_compile.h)\n";
  for (const PendingBranch* m : members) text += "\n// ----- " + m->what + "\n" + m->source;
  return text;
}

BatchCompileSummary compile_in_batches(const std::vector<SpNetwork>& networks,
                                       const CompiledModels& models,
                                       const BatchCompileOptions& options) {
  BatchCompileSummary summary;
  summary.networks = networks.size();
  const auto t0 = Clock::now();
  std::vector<PendingBranch> pending;
  for (const SpNetwork& n : networks) {
    auto p = models.pending(n);
    if (!p) {
      ++summary.not_needed;
      continue;
    }
    // Two networks of one structure (the same key) are compiled once.
    const bool seen = std::any_of(pending.begin(), pending.end(),
                                  [&](const PendingBranch& q) { return q.key == p->key; });
    if (seen) {
      ++summary.not_needed;
      continue;
    }
    pending.push_back(std::move(*p));
  }
  summary.derive_seconds = seconds_since(t0);
  summary.compiled = pending.size();
  const std::size_t per = std::max<std::size_t>(1, options.per_library);
  std::vector<std::vector<const PendingBranch*>> batches;
  for (std::size_t i = 0; i < pending.size(); i += per) {
    std::vector<const PendingBranch*> batch;
    for (std::size_t k = i; k < std::min(pending.size(), i + per); ++k)
      batch.push_back(&pending[k]);
    batches.push_back(std::move(batch));
  }
  summary.libraries = batches.size();
  summary.library_paths.resize(batches.size());
  if (options.progress && !pending.empty()) options.progress(0, pending.size());
  const auto t1 = Clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::size_t done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t b; (b = next++) < batches.size();) {
      try {
        summary.library_paths[b] = compile_batch(batches[b], models.options());
      } catch (...) {
        // The other batches are still compiled; the first failure is rethrown at the end.
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        continue;
      }
      std::lock_guard<std::mutex> lock(mutex);
      done += batches[b].size();
      if (options.progress) options.progress(done, pending.size());
    }
  };
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::clamp(options.threads > 0 ? options.threads : cores, 1,
                                 static_cast<int>(std::max<std::size_t>(1, batches.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  summary.compile_seconds = seconds_since(t1);
  if (failure) std::rethrow_exception(failure);
  return summary;
}

}  // namespace hisnet::codegen
