#pragma once
/// \file
/// A small thread pool for tasks with dependencies (the study's limit lattice: a candidate
/// starts from the optima of the simpler candidates it contains, so it waits for them).

#include <cstddef>
#include <functional>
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

/// The levels of run_with_dependencies (deps must be acyclic; weights empty: all 0).
std::vector<double> task_levels(const std::vector<std::vector<std::size_t>>& deps,
                                const std::vector<double>& weights);

}  // namespace hisnet::study
