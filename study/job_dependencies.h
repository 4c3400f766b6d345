#pragma once
/// \file
/// A small thread pool for tasks with dependencies (the study's limit lattice: a candidate
/// starts from the optima of the simpler candidates it contains, so it waits for them).

#include <cstddef>
#include <functional>
#include <vector>

namespace hisnet::study {

/// Runs tasks 0..n-1 on `threads` workers (>= 1). Task i starts only after every task listed in
/// deps[i] has finished; among the ready tasks the lowest index goes first. After the first
/// exception no further task starts (running ones finish) and it is rethrown. Throws
/// std::invalid_argument for a dependency out of range or a cycle (before running anything).
void run_with_dependencies(std::size_t n, const std::vector<std::vector<std::size_t>>& deps,
                           int threads, const std::function<void(std::size_t)>& task);

}  // namespace hisnet::study
