#pragma once
/// \file
/// Two-terminal series-parallel networks as immutable value types.
///
/// Text form (the infix grammar peers use): `+` is series (common flow, impedances add), `|` is
/// parallel (common pressure drop, admittances add; `||` and U+2016 are read as `|`), parentheses
/// group: `R + (I | C)`,
/// `C | (R + I)`, `R1 | R2 | C`. Mixing `+` and `|` at one level without parentheses is rejected
/// as ambiguous.
///
/// Every SpNetwork is kept in canonical form: nested series (parallel) compositions are flattened
/// and operands are sorted by `SpNetwork::compare` (elements before compounds, elements R < I < C
/// then by natural name order, compounds by size). Two networks equal up to commutativity and
/// associativity therefore print equally and compare equal.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "network/element.h"

namespace hisnet {

class SpNetwork {
 public:
  enum class Type { Element, Series, Parallel };

  /// A single element; throws ValueError for an invalid name.
  static SpNetwork element(std::string name);
  /// Series composition of two or more networks (flattened, sorted).
  static SpNetwork series(std::vector<SpNetwork> parts);
  /// Parallel composition of two or more networks (flattened, sorted).
  static SpNetwork parallel(std::vector<SpNetwork> parts);

  SpNetwork(const SpNetwork&) = default;
  SpNetwork(SpNetwork&&) noexcept = default;
  SpNetwork& operator=(const SpNetwork&) = default;
  SpNetwork& operator=(SpNetwork&&) noexcept = default;

  Type type() const;
  bool is_element() const { return type() == Type::Element; }
  /// Element name; only for Type::Element.
  const std::string& name() const;
  /// Element kind; only for Type::Element.
  ElementKind kind() const;
  /// Operands of a series or parallel composition (empty for an element).
  const std::vector<SpNetwork>& parts() const;

  /// Number of elements.
  int size() const;
  /// Element names in canonical order.
  std::vector<std::string> element_names() const;
  /// Element count per kind: {R, I, C}.
  std::array<int, 3> kind_counts() const;

  /// The canonical text, e.g. `R + (I | C)`.
  std::string to_string() const;

  /// Total order on canonical networks (negative, zero, positive).
  static int compare(const SpNetwork& a, const SpNetwork& b);
  bool operator==(const SpNetwork& other) const { return compare(*this, other) == 0; }
  bool operator!=(const SpNetwork& other) const { return compare(*this, other) != 0; }
  bool operator<(const SpNetwork& other) const { return compare(*this, other) < 0; }

  /// A copy with every element renamed by `rename(old_name)`; re-sorted.
  template <class F>
  SpNetwork renamed(F&& rename) const;

 private:
  struct Node;
  explicit SpNetwork(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  static SpNetwork compose(Type type, std::vector<SpNetwork> parts);
  std::shared_ptr<const Node> node_;
};

/// What a limit of one element value (0 or ∞) leaves of a network.
enum class ValueLimit { Zero, Infinity };
struct LimitedNetwork {
  enum class Kind { Network, Short, Open } kind;
  std::optional<SpNetwork> network;  ///< set when kind == Network
};

/// The degenerate network when element `name` goes to 0 or ∞ (docs/MODEL.md §7):
/// R, I → 0 short, → ∞ open; C → 0 open, → ∞ short. Throws ValueError when `name` is absent.
LimitedNetwork limit(const SpNetwork& network, std::string_view name, ValueLimit to);

/// Deepest parenthesis nesting parse_sp_network accepts. Every function over an SpNetwork
/// recurses once per level (to_string, compare, the impedance algebra), so the cap bounds their
/// stack use; real networks nest a few levels (the 17 candidates of R=1,I=1,C=1 at most 2).
inline constexpr int kMaxSpNestingDepth = 200;
/// Longest expression text parse_sp_network accepts (1 MiB, ~100 000 elements).
inline constexpr std::size_t kMaxSpExpressionBytes = std::size_t{1} << 20;

/// Parses the infix form. Errors are ParseError with source, line 1 and the column; also for
/// nesting deeper than kMaxSpNestingDepth and text longer than kMaxSpExpressionBytes.
SpNetwork parse_sp_network(std::string_view text, const std::string& source = "<expression>");

// ---------------------------------------------------------------------------------------------
struct SpNetwork::Node {
  Type type;
  std::string name;              // Element
  ElementKind kind{};            // Element
  std::vector<SpNetwork> parts;  // Series / Parallel
  int size = 1;
};

template <class F>
SpNetwork SpNetwork::renamed(F&& rename) const {
  if (is_element()) return element(rename(name()));
  std::vector<SpNetwork> out;
  out.reserve(parts().size());
  for (const auto& p : parts()) out.push_back(p.renamed(rename));
  return compose(type(), std::move(out));
}

}  // namespace hisnet
