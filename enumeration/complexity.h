#pragma once
/// \file
/// The element content of a search: how many resistances, inertances and compliances a
/// candidate network may use. Text form `R=1,I=1,C=1` or `R=2,C=1` (missing kinds are 0).

#include <string>
#include <string_view>

#include "network/element.h"
#include "network/sp_network.h"

namespace hisnet {

struct Complexity {
  int R = 0, I = 0, C = 0;

  int total() const { return R + I + C; }
  int count(ElementKind kind) const;
  /// Canonical text, kinds with count 0 omitted: `R=2,C=1`.
  std::string to_string() const;
  bool operator==(const Complexity& other) const = default;
};

/// Parses `R=1,I=1,C=1`. ParseError (with column) for malformed text, a negative or non-integer
/// count, an unknown kind letter or a repeated kind; ValueError when every count is zero.
Complexity parse_complexity(std::string_view text, const std::string& source = "<elements>");

/// The element content of a network.
Complexity complexity_of(const SpNetwork& network);

/// True when `inner` uses no more of any kind than `outer`.
bool fits_within(const Complexity& inner, const Complexity& outer);

}  // namespace hisnet
