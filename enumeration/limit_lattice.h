#pragma once
/// \file
/// The limit lattice of a candidate list (docs/DESIGN.md, "Limit lattice"): candidate A
/// *contains* candidate B when one element value of A going to 0 or ∞ (a short or an open,
/// network/sp_network.h `limit`) leaves a network of B's shape. The optimum of B, with the
/// vanishing element at its bound, is then a start point of A, and A's optimum can be no worse
/// than B's. Structural only: no algebra, no values.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "network/sp_network.h"

namespace hisnet {

/// One edge A -> B of the lattice.
struct LimitEdge {
  std::size_t target = 0;  ///< index of B in the candidate list
  std::string element;     ///< the element of A that vanishes
  ValueLimit to = ValueLimit::Zero;
  /// A's remaining element names -> B's element names (a shape isomorphism).
  std::map<std::string, std::string> names;
};

/// A map from a's element names to b's when a and b have the same shape (series-parallel
/// structure with element kinds, names ignored); nullopt otherwise.
std::optional<std::map<std::string, std::string>> shape_isomorphism(const SpNetwork& a,
                                                                    const SpNetwork& b);

/// For every network of the list, its edges to the other networks of the list (in element
/// order, 0 before ∞). Limits that leave a short, an open, or a network not in the list give
/// no edge. Networks of equal shape are not limits of each other.
std::vector<std::vector<LimitEdge>> limit_lattice(const std::vector<SpNetwork>& networks);

}  // namespace hisnet
