#pragma once
/// \file
/// Generic networks of the structure–immittance approach (docs/MODEL.md §7; Zhang, Jiang & Neild,
/// Proc. R. Soc. A 2017): a few networks with extra *slot* elements such that every candidate
/// of the content is a special case, reached by sending element values to 0 or ∞.
///
/// Construction. One kind is *free* (default: compliance if present, else inertance, else
/// resistance; compliance plays the spring's role of the 2017 paper). The other elements form
/// *binary backbones*: every binary tree over them (each compound has exactly two operands, and
/// a series may hold a series, so that every grouping of operands is a node), one per tree up
/// to swapping operands, ordered by a canonical key (GN1, GN2, ...). A free element is then
/// inserted at every distinct *slot* of the backbone at once:
///  - the root has a series slot (numbered first) and a parallel slot (numbered last); the one
///    of the root's own type joins the root composition and the other wraps the result;
///  - every other node has one slot, of the type opposite to its parent's (a series slot next
///    to a child of a series node would be the same as a slot further up);
///  - slots are numbered in depth-first order: a node's series slot, its operands (R before I
///    before C, smaller first), its parallel slot;
///  - a slot is skipped when the new element would sit in one composition with an existing
///    free element, since the two would merge (C_1 + C_2 ≡ C).
/// With f free elements this is repeated f times on the (still binary) result; slots of later
/// rounds are numbered after earlier ones. A slot that is not used goes to a short when in
/// series (C → ∞, R or I → 0) and to an open when in parallel (C → 0, R or I → ∞).
/// Binary backbones matter from three non-free elements on: with only the flattened backbone
/// R1 + R2 + I there is no slot for C in R1 + (C | (R2 + I)).
///
/// For R=1,I=1,C=1 the backbones are R + I and R | I and the result is GN1/GN2 of docs/MODEL.md §7
/// with one difference of labels only: our C_2 sits at R and C_3 at I (docs/MODEL.md: C_2 at I,
/// C_3 at R), because operands are visited in canonical order (R before I).
///
/// Claim, tested for the contents listed in enumeration/README.md: every network of the up-to
/// catalogue, after same-kind sibling merges (family.h rule 1), is a limit of one of the
/// generic networks. Networks with unmerged same-kind siblings (R1 + R2) are covered only via
/// their merged form, which has the same impedances.

#include <optional>
#include <string>
#include <vector>

#include "enumeration/complexity.h"
#include "network/sp_network.h"

namespace hisnet {

enum class SlotPosition { Series, Parallel };

struct GenericSlot {
  std::string name;       ///< e.g. C_1
  SlotPosition position;  ///< series or parallel with the node it was inserted at
  ValueLimit unused;      ///< the value that removes it: short in series, open in parallel
  int round = 1;          ///< insertion round (1..number of free elements)
};

struct GenericNetwork {
  std::string id;  ///< GN1, GN2, ...
  /// The non-free elements (flattened; the free element alone when there are none).
  SpNetwork backbone;
  SpNetwork network;  ///< backbone plus slot elements
  std::vector<GenericSlot> slots;
};

struct GenericOptions {
  std::optional<ElementKind> free_kind;  ///< default: default_free_kind(content)
};

/// Compliance if the content has one, else inertance, else resistance.
ElementKind default_free_kind(const Complexity& content);

/// The generic networks of a content. Throws ValueError when the free kind is absent from it.
std::vector<GenericNetwork> generic_networks(const Complexity& content,
                                             const GenericOptions& options = {});

/// Every network reachable from `network` by sending any of its elements to 0 or ∞ (others
/// kept finite), after same-kind sibling merges, in catalogue form; sorted, no duplicates.
std::vector<SpNetwork> reachable_networks(const SpNetwork& network);

}  // namespace hisnet
