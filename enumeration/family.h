#pragma once
/// \file
/// Families: candidates that give the same set of impedances once placed, found by a
/// structural reduction (no algebra). Candidates are marked with their family, never dropped.
///
/// Reduction rules, applied bottom-up until nothing changes:
///  1. Same-kind sibling elements merge (every context): R1 + R2 ≡ R, R1 | R2 ≡ R, I1 + I2 ≡ I,
///     I1 | I2 ≡ I, C1 + C2 ≡ C, C1 | C2 ≡ C; a composition left with one operand is that
///     operand. Compound siblings never merge, even when equal.
///  3. Foster/Cauer pairs (every context): A | (B + X) ≡ A + (B | X) for elements A, B of one
///     kind and X of another. Both realise exactly the same impedances over positive values
///     (for R, R, C: every first-order Z with 0 < Z(∞) < Z(0); the other kind pairs follow by
///     the s -> 1/s and R-C/R-L correspondences), with the closed-form map a' = a + b,
///     b' = a (a + b) / b, x' = x (a + b)^2 / b^2 on the weights R, I, 1/C (docs/DESIGN.md).
///     The series orientation is the normal form; replacing a sub-network by an equivalent one
///     keeps the family (congruence), so the rule applies anywhere in the network.
///  2. FamilyContext::SeriesCompliance only (the candidate sits in series with a compliance,
///     e.g. the accumulator C_A of docs/MODEL.md §3.2): a compliance operand of a top-level series
///     merges into that compliance and is removed. A candidate that is one compliance reduces to
///     nothing (a short): Z_b = 1/(C_A s) alone.
/// The family key is the catalogue form (canonical.h) of the reduced network, or `short`.

#include <optional>
#include <string>

#include "network/sp_network.h"

namespace hisnet {

enum class FamilyContext {
  Standalone,        ///< the candidate on its own: rule 1 only
  SeriesCompliance,  ///< in series with a host compliance: rules 1 and 2
};

struct FamilyKey {
  /// The reduced network in catalogue naming; nullopt when the candidate reduces to a short.
  std::optional<SpNetwork> network;
  /// `network->to_string()`, or "short".
  std::string text() const { return network ? network->to_string() : "short"; }
  bool operator==(const FamilyKey& other) const { return text() == other.text(); }
};

/// Rule 1 only: same-kind sibling elements merged; the merged element keeps the first name
/// in canonical order. Never empty.
SpNetwork merge_same_kind_siblings(const SpNetwork& network);

/// Rules 1 and 3 to a fixpoint: same-kind siblings merged, every Foster/Cauer pair in series
/// orientation.
SpNetwork foster_cauer_normal_form(const SpNetwork& network);

/// True when no rule applies: the candidate is its own family's simplest member.
bool is_irreducible(const SpNetwork& candidate, FamilyContext context);

/// The family key of a candidate in a context.
FamilyKey family_key(const SpNetwork& candidate, FamilyContext context);

/// "standalone" / "series-compliance".
const char* to_string(FamilyContext context);

}  // namespace hisnet
