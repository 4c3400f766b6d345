#pragma once
/// \file
/// Catalogue form of a series-parallel network: the network up to commutativity and
/// associativity (SpNetwork's canonical form) with elements of one kind interchangeable.
///
/// The *shape order* is SpNetwork::compare with element names ignored: elements before
/// compounds, elements R < I < C, compounds by size, then series before parallel, then more
/// operands first, then operands lexicographically. Sorting every operand list by it and then
/// naming the elements in print order gives the *catalogue naming*: a kind that occurs once is
/// the bare letter (`R`), a kind that occurs n ≥ 2 times is `R1..Rn` from left to right. The
/// result is again SpNetwork-canonical (earlier operands hold the smaller numbers), so it prints
/// with the numbers of each kind increasing: `R1 + R2`, `R1 | (R2 + C)`.

#include "network/sp_network.h"

namespace hisnet {

/// Shape order (negative, zero, positive); zero when the networks differ only in names.
int compare_shapes(const SpNetwork& a, const SpNetwork& b);

/// The network renamed to the catalogue naming. Two networks have the same catalogue form
/// exactly when they have the same shape, e.g. `R2 + R1`, `R1 + R2` and `Ra + Rb`.
SpNetwork canonical_network(const SpNetwork& network);

}  // namespace hisnet
