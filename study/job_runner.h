#pragma once
/// \file
/// Runs a study's jobs (docs/DESIGN.md, "The study"): each job is reused from the result store
/// when a record with its config hash is there, else computed on one of `threads` workers once
/// the jobs it depends on are done, and its record appended (fsync'd) as soon as it finishes,
/// so an interrupted study resumes where it stopped. Generic over what a job computes.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/result_store.h"

namespace hisnet::study {

struct StudyJob {
  std::string id;                       ///< for messages
  std::string config_hash;              ///< what the result store knows it by
  std::vector<std::size_t> depends_on;  ///< jobs whose results this one reads (run first)
  /// Expected cost (any unit, > 0): ready jobs on the longest weighted path of the dependency
  /// graph start first (run_with_dependencies). Only the order changes, never a result.
  double weight = 1.0;
};

struct JobCallbacks {
  /// Adopts a stored record as job k's result; false to compute it anyway (e.g. the record
  /// belongs to another report id). Called on the calling thread, before any job runs.
  std::function<bool(std::size_t k, const nlohmann::json& record)> reuse;
  /// Computes job k and keeps its result; returns the record to store. Called on a worker, after
  /// every job in depends_on has finished (computed or reused).
  std::function<nlohmann::ordered_json(std::size_t k)> compute;
  /// Adopts the record of job k computed by another process (distributed.h); unset: `reuse`.
  std::function<bool(std::size_t k, const nlohmann::json& record)> adopt;
  /// Job k is done (reused or computed): for progress reports. Called under a lock.
  std::function<void(std::size_t k, bool reused)> finished;
};

struct JobRunSummary {
  std::vector<char> reused;  ///< per job
  int reused_count = 0;
  int threads = 0;  ///< workers used
};

/// `threads` <= 0: every core. The workers are capped at the jobs left to compute. The first
/// exception of a job stops further jobs from starting and is rethrown; records already
/// appended stay.
JobRunSummary run_jobs(const std::vector<StudyJob>& jobs, int threads, ResultStore* store,
                       const JobCallbacks& callbacks);

}  // namespace hisnet::study
