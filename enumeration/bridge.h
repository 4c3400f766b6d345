#pragma once
/// \file
/// Two-terminal networks that are not series-parallel: the Wheatstone bridge (5 elements) and
/// its extensions. They are not SpNetworks; each is a Netlist with port P from node p to the
/// reference node 0.
///
/// **Distinct** means, consistently with catalogue.h: not the same up to node renaming that
/// keeps the terminal pair (possibly swapped: Z does not depend on the port's orientation),
/// element kinds (labelled: identities), and commuting and re-associating series and parallel
/// compositions anywhere (R + C in a bridge arm is C + R; a series of a bridge and an element
/// is one network whichever end the element is at). Admitted graphs have no self-loops, are
/// connected, every element lies on a simple path from p to 0 (else it carries no flow), and
/// they do not reduce to one element by series and parallel reductions. The canonical form
/// (`key`) reduces series/parallel groups to labelled edges, splits at cut vertices and at the
/// terminals, and labels what remains (a prime block such as the bridge) by brute force over
/// node permutations; sizes are therefore limited to kMaxBridgeElements. Plain graph
/// isomorphism would count more: it tells R + C from C + R inside an arm.
///
/// **Ids** `B1, B2, ...`: by number of elements, then content (as catalogue.h), then the
/// canonical key (text order). **Naming** as catalogue.h (bare letter for a kind that occurs once,
/// else R1..Rn in canonical edge order; labelled: the content's fixed names). Internal nodes
/// are n1, n2, ... in canonical order.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "enumeration/catalogue.h"
#include "enumeration/complexity.h"
#include "network/netlist.h"

namespace hisnet {

inline constexpr int kMaxBridgeElements = 7;

struct BridgeNetwork {
  std::uint64_t index = 0;  ///< 1-based position in the id order
  std::string id;           ///< "B" + index
  Netlist netlist;          ///< two-terminal: port P between p and 0
  Complexity content;
  /// The netlist's edges, e.g. `R1(p,n1) R2(p,n2) R3(0,n1) R4(0,n2) C(n1,n2)`.
  std::string edges;
  /// Canonical form: S(..) series, P(..) parallel, B[..] prime block edges `a-b:label`.
  std::string key;
};

/// How many bridge networks a listing has (generates them; limited to kMaxBridgeElements).
std::uint64_t count_bridges(const Complexity& content, EnumerationMode mode, bool labelled = false);

/// Streams the bridge networks (sizes 5 and up) in id order. options.mode, labelled and limit
/// apply as in catalogue.h; families are not defined for bridges. ValueError for contents with
/// more than kMaxBridgeElements elements (exact) or up-to sizes beyond it.
void enumerate_bridges(const Complexity& content, const EnumerationOptions& options,
                       const std::function<void(const BridgeNetwork&)>& sink);

std::vector<BridgeNetwork> list_bridges(const Complexity& content,
                                        const EnumerationOptions& options = {});

namespace detail {
/// Brute-force census used as an independent check of catalogue.h: the number of admitted
/// two-terminal graphs with this exact content that are (or are not) series-parallel.
std::uint64_t count_two_terminal_networks(const Complexity& content, bool labelled,
                                          bool series_parallel);
}  // namespace detail

}  // namespace hisnet
