#pragma once
/// \file
/// The element content of a search: how many resistances, inertances and compliances a
/// candidate network may use. Text form `R=1,I=1,C=1` or `R=2,C=1` (missing kinds are 0).

#include <string>
#include <string_view>

#include "network/element.h"
#include "network/sp_network.h"

namespace hisnet {

/// Largest count of one kind parse_complexity accepts. Enumeration is exponential in the
/// element count (R=2,I=2,C=2 already gives thousands of networks), so this is far beyond any
/// search that finishes; it keeps total() well inside int.
inline constexpr int kMaxElementCount = 1000;

struct Complexity {
  int R = 0, I = 0, C = 0;

  /// R + I + C, summed in 64 bits so that no counts overflow it.
  long long total() const {
    return static_cast<long long>(R) + static_cast<long long>(I) + static_cast<long long>(C);
  }
  int count(ElementKind kind) const;
  /// Canonical text, kinds with count 0 omitted: `R=2,C=1`.
  std::string to_string() const;
  bool operator==(const Complexity& other) const = default;
};

/// Parses `R=1,I=1,C=1`. ParseError (with column) for malformed text, a negative or non-integer
/// count, a count above kMaxElementCount, an unknown kind letter or a repeated kind; ValueError
/// when every count is zero.
Complexity parse_complexity(std::string_view text, const std::string& source = "<elements>");

/// The element content of a network.
Complexity complexity_of(const SpNetwork& network);

/// True when `inner` uses no more of any kind than `outer`.
bool fits_within(const Complexity& inner, const Complexity& outer);

}  // namespace hisnet
