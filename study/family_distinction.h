#pragma once
/// \file
/// Telling families apart (docs/DESIGN.md, "Families"). The reduction rules of
/// enumeration/family.h prove that members of one family realise the same set of branch
/// operators G(s) = P(s)/Q(s); this proves, where it can, that two families do not:
///  - support: which powers of s have a nonzero coefficient in P and in Q. For a
///    series-parallel network every coefficient is a polynomial in the element values with
///    positive coefficients, so a coefficient that is nonzero at one positive point is nonzero
///    at every positive point: two families with different supports share no G(s) (assuming,
///    as for the canonical networks enumerated here, that P and Q have no common factor for
///    generic values).
///  - dimension: the generic rank of the map from element values to G(s) (the coefficients up
///    to a common scale), i.e. how many independent parameters the set of G(s) has. Sets of
///    different dimensions differ. The rank is read from the singular values of the Jacobian
///    of the relative coefficients at seeded random points, and counted only when the gap
///    between the kept and the dropped singular values is unmistakable.
/// Pairs that neither test separates are reported as undecided.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/models/network_model.h"

namespace hisnet::study {

struct BranchStructure {
  std::vector<int> support_P;  ///< powers of s with a nonzero coefficient in P
  std::vector<int> support_Q;  ///< the same for Q
  int dimension = -1;          ///< generic rank of values -> G(s); -1 when the gap is unclear
};

/// Support and dimension of a model's branch operator, at seeded random element values.
BranchStructure branch_structure(const runtime::NetworkModel& model, std::uint64_t seed = 1);

enum class FamilyDistinction { kDifferentSupport, kDifferentDimension, kUndecided };
const char* to_string(FamilyDistinction d);

FamilyDistinction distinguish(const BranchStructure& a, const BranchStructure& b);

/// The pairwise distinctions of a study's families.
struct FamilySeparation {
  std::vector<std::string> families;  ///< family ids (representatives), in first-seen order
  int different_support = 0;
  int different_dimension = 0;
  std::vector<std::pair<std::string, std::string>> undecided;  ///< family id pairs
  /// Families none of whose members' models could be built (every member failed): not
  /// compared, and not in `families`.
  std::vector<std::string> without_model;
  int pairs() const { return static_cast<int>(families.size() * (families.size() - 1) / 2); }
};

/// Compares every pair of families among `representatives` (one model per family, ids given).
FamilySeparation separate_families(const std::vector<const runtime::NetworkModel*>& models,
                                   const std::vector<std::string>& ids);

}  // namespace hisnet::study
