#pragma once
/// \file
/// A family is optimised once (docs/DESIGN.md, "Families"): the members of a family realise the
/// same set of branch operators G(s) as its representative, so the representative's optimum is
/// theirs too. This finds a member's own element values that realise a given G(s) (the
/// representative's optimum), by fitting the member's branch operator to it inside the member's
/// bounds. The fit is verified, not assumed: it is accepted only when the two rational functions
/// agree to rounding at more frequencies than their degrees (so they are the same function),
/// and the study then evaluates the member's cost at the fitted values.

#include <cstdint>
#include <vector>

#include "runtime/models/network_model.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/vehicle/branch_operator.h"

namespace hisnet::optimization {

/// Largest relative disagreement max_k |G_a(j w_k) / G_b(j w_k) - 1| over the fit's frequency
/// grid (kFitFrequencies log-spaced angular frequencies from 1e-2 to 1e6 rad/s). Infinity when
/// either is not finite there.
double branch_mismatch(const runtime::BranchOperator& a, const runtime::BranchOperator& b);

/// Number of grid frequencies; more than deg P + deg Q + 1 of any supported branch, so two
/// branch operators that agree on the whole grid are one rational function.
inline constexpr int kFitFrequencies = 32;

/// Agreement below which a fit counts as realising the target (the grid evaluation itself
/// rounds at ~1e-15; a different function misses by orders of magnitude more).
inline constexpr double kRealisedMismatch = 1e-8;

struct FamilyRealisation {
  bool realised = false;       ///< mismatch <= kRealisedMismatch
  std::vector<double> values;  ///< the member's values (its parameters() order) of the best fit
  double mismatch = 0.0;       ///< branch_mismatch of the best fit against the target
  int evaluations = 0;         ///< branch-operator evaluations spent (not cost evaluations)
};

/// Fits member's element values (inside vars' bounds, log-scaled; BOBYQA from `starts` first,
/// physical values in vars order, 0 = geometric mid-point, then from the mid-point and seeded
/// random points) so that member.branch(values) equals `target`; stops at the first fit that
/// realises it. A point the member cannot evaluate counts as a miss.
FamilyRealisation realise_branch(const runtime::NetworkModel& member,
                                 const std::vector<Variable>& vars,
                                 const runtime::BranchOperator& target,
                                 const std::vector<std::vector<double>>& starts,
                                 std::uint64_t seed);

}  // namespace hisnet::optimization
