#pragma once
/// \file
/// Where the local stages start (docs/DESIGN.md "The optimiser"): the given start points first,
/// then the global stage's distinct good points, or seeded random points without a global
/// stage. Internal to hisnet_optimization.

#include <cstddef>
#include <vector>

#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/optimizer_run.h"

namespace hisnet::optimization {

/// Local start points considered at most.
inline constexpr std::size_t kMaxStarts = 1000;

/// Greedy choice of distinct points from the archive: feasible points by f, then infeasible
/// ones by g, each at least start_separation (max-norm in u) from every one chosen before; at
/// most max_starts.
std::vector<std::vector<double>> distinct_archive_points(const std::vector<Record>& archive,
                                                         const OptimizerOptions& options,
                                                         std::size_t max_starts);

/// The local stages' start points, in order: the warm starts (u of the given start points),
/// then the archive's distinct points not too near them; without a global stage, the initial
/// point (when there are no warm starts) and seeded random points up to kMaxStarts.
std::vector<std::vector<double>> choose_starts(const std::vector<Record>& archive,
                                               const std::vector<std::vector<double>>& warm,
                                               const std::vector<double>& initial,
                                               const OptimizerOptions& options);

}  // namespace hisnet::optimization
