#pragma once
/// \file
/// The catalogue of two-terminal series-parallel networks for an element content.
///
/// **Distinct** means: different up to commutativity and associativity of series and parallel
/// composition, with elements of one kind interchangeable (unlabelled shapes). `R1 + R2` and
/// `R2 + R1` are one network; `R + (R | C)` and `(R + R) | C` are two. No other equivalence
/// is applied here (no merging of `R1 + R2` into `R`, no duality, no Y-Δ): family.h marks
/// those. With `labelled`, every element is its own species, as if it had a kind of its own.
///
/// **Modes**: up-to (default) lists every network using a non-empty sub-multiset of the
/// elements; exact lists those using all of them.
///
/// **Naming**: catalogue naming (canonical.h), per network: a kind that occurs once is the bare
/// letter, n ≥ 2 of a kind are `R1..Rn` in print order. Labelled: element names are fixed by
/// the content (`R1, R2, I, C` for R=2,I=1,C=1) and a network uses a subset of them.
///
/// **Ids** `N1, N2, ...` are positions in this order, the same in both modes (exact mode lists
/// a tail of the up-to catalogue) and fixed for a content:
///  1. number of elements;
///  2. content: the sorted element lists (R < I < C) compared lexicographically, so for two
///     elements RI < RC < IC (labelled: R1R2 < R1I < ...);
///  3. number of top-level operands, more first (R + I + C before R + (I | C));
///  4. series before parallel;
///  5. operands lexicographically in shape order (canonical.h).
/// For R=1,I=1,C=1 this is the N1..N17 table of docs/MODEL.md §7 exactly.
///
/// Generation streams in id order with memory for the shapes smaller than the content only
/// (shape_generator.h); counting uses a closed recurrence and generates nothing.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "enumeration/complexity.h"
#include "enumeration/family.h"
#include "network/errors.h"
#include "network/sp_network.h"

namespace hisnet {

enum class EnumerationMode { UpTo, Exact };
const char* to_string(EnumerationMode mode);  ///< "up-to" / "exact"

inline constexpr std::uint64_t kDefaultNetworkLimit = 100000;

struct EnumerationOptions {
  EnumerationMode mode = EnumerationMode::UpTo;
  bool labelled = false;
  /// The most networks one listing may produce; 0 means no limit.
  std::uint64_t limit = kDefaultNetworkLimit;
  /// When set, every network also gets its family (family.h) in this context.
  std::optional<FamilyContext> families;
};

struct EnumeratedNetwork {
  std::uint64_t index = 0;  ///< 1-based position in the id order
  std::string id;           ///< "N" + index
  SpNetwork network;
  Complexity content;
  /// Id of the simplest network of the same family (itself when irreducible); families only.
  std::string family_id;
  /// The family representative is reached only as a limit: a candidate that reduces to a short
  /// is put with `R` (the short is its R → 0 limit; N3 ≡ N1 in docs/MODEL.md §7).
  bool family_by_limit = false;
};

/// A listing larger than the limit. The message gives the count and how to raise the limit.
class OutputLimitError : public ValueError {
 public:
  OutputLimitError(std::uint64_t count, std::uint64_t limit, const std::string& what);
  std::uint64_t count() const { return count_; }
  std::uint64_t limit() const { return limit_; }

 private:
  std::uint64_t count_, limit_;
};

/// Saturates at UINT64_MAX ("more than can be counted").
inline constexpr std::uint64_t kCountSaturated = UINT64_MAX;

/// How many networks a listing has, without generating them.
std::uint64_t count_networks(const Complexity& content, EnumerationMode mode,
                             bool labelled = false);

/// Streams every network, in id order, to `sink`. Throws OutputLimitError before generating
/// anything when the count exceeds options.limit.
void enumerate_networks(const Complexity& content, const EnumerationOptions& options,
                        const std::function<void(const EnumeratedNetwork&)>& sink);

/// The listing as a vector (same order, same limit).
std::vector<EnumeratedNetwork> list_networks(const Complexity& content,
                                             const EnumerationOptions& options = {});

/// Throws OutputLimitError when count > limit (limit 0: never). `what` names the listing.
void check_output_limit(std::uint64_t count, std::uint64_t limit, const std::string& what);

/// "N" + index.
std::string network_id(std::uint64_t index);

}  // namespace hisnet
