#pragma once
/// \file
/// Internal: how many series-parallel networks each sub-multiset of species has, without
/// generating them (the multivariate Euler transform). Counts saturate at kSaturated.
///
/// S(m), the number of series-rooted networks with content m (|m| ≥ 2), is the coefficient of
/// x^m in Π_{0 < p < m} (1 − x^p)^(−A(p)), where A(p) = 1 for one element and S(p) otherwise
/// (the children of a series node are elements or parallel networks, and there are as many
/// parallel-rooted as series-rooted networks by series/parallel duality). The total for m is 1
/// for one element and 2 S(m) otherwise.

#include <cstdint>
#include <vector>

#include "enumeration/species_space.h"

namespace hisnet::detail {

inline constexpr std::uint64_t kSaturated = UINT64_MAX;

/// Saturating arithmetic on counts.
std::uint64_t add_counts(std::uint64_t a, std::uint64_t b);
std::uint64_t mul_counts(std::uint64_t a, std::uint64_t b);

/// Networks per sub-multiset (index = multiset), total over both root types.
std::vector<std::uint64_t> sp_counts_per_multiset(const SpeciesSpace& space);

}  // namespace hisnet::detail
