#pragma once
/// \file
/// A small thread pool for tasks with dependencies (the study's limit lattice: a candidate
/// starts from the optima of the simpler candidates it contains, so it waits for them).

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

namespace hisnet::study {

/// Runs tasks 0..n-1 on `threads` workers (>= 1). Task i starts only after every task listed in
/// deps[i] has finished. Among the ready tasks the one with the longest weighted path to the
/// end of the graph goes first (its level: weights[i] plus the largest level of the tasks that
/// depend on it; "highest level first", so the critical path of the limit lattice starts as
/// early as it can and the last task does not run alone), ties and empty `weights` by the
/// lowest index. After the first exception no further task starts (running ones finish) and it
/// is rethrown. Throws std::invalid_argument for a dependency out of range, a cycle (before
/// running anything) or a weights list of another length than n (when not empty).
void run_with_dependencies(std::size_t n, const std::vector<std::vector<std::size_t>>& deps,
                           int threads, const std::function<void(std::size_t)>& task,
                           const std::vector<double>& weights = {});

/// The ready tasks of a dependency graph in run_with_dependencies' order: the highest level
/// first, ties by the lowest index. Each task's unfinished dependencies are counted, so taking
/// a task and finishing one cost O(log n) plus its dependents, not a scan of every task (rank 0
/// of an MPI study dispatches every job of a sweep through one: docs/DESIGN.md, "Studies on
/// MPI"). Not thread-safe: the caller holds its lock.
class ReadyQueue {
 public:
  /// `level`: one per task (task_levels). `done`: the tasks finished before the run (results
  /// reused from a store), empty for none; they are never taken, even when a task they depend
  /// on is not done (a store may keep a result without the results it was computed from). Throws
  /// std::invalid_argument for lists of another length than deps.
  ReadyQueue(const std::vector<std::vector<std::size_t>>& deps, std::vector<double> level,
             const std::vector<char>& done = {});
  /// Takes the next ready task (it is not offered again), or nullopt when none is ready now.
  std::optional<std::size_t> take();
  /// Task k (taken earlier) finished: the tasks whose last unfinished dependency it was become
  /// ready.
  void finish(std::size_t k);

 private:
  // The queue's order: a lower level, then a higher index, comes later. The heap algorithms
  // copy the comparator on every push and pop, so it shares the levels, never copies them.
  struct Later {
    std::shared_ptr<const std::vector<double>> level;
    bool operator()(std::size_t a, std::size_t b) const {
      const std::vector<double>& l = *level;
      return l[a] != l[b] ? l[a] < l[b] : a > b;
    }
  };
  std::vector<std::vector<std::size_t>> dependents_;
  std::vector<std::size_t> unfinished_;  // unfinished dependencies per task
  std::priority_queue<std::size_t, std::vector<std::size_t>, Later> ready_;
};

/// The levels of run_with_dependencies (deps must be acyclic; weights empty: all 0).
std::vector<double> task_levels(const std::vector<std::vector<std::size_t>>& deps,
                                const std::vector<double>& weights);

}  // namespace hisnet::study
