#pragma once
/// \file
/// A fixed set of evaluators for the determinism tests. The symbols can be created in forward
/// or reverse name order, after any number of unrelated symbols, so GiNaC's serials (and with
/// them its term order) differ while the mathematics stays the same.

#include <string>

namespace hisnet::codegen::testing {

struct SymbolCreation {
  bool reverse = false;   ///< create the symbols in reverse name order
  int extra_symbols = 0;  ///< create this many unrelated symbols first
};

/// The complete emitted source of the determinism cases.
std::string determinism_source(const SymbolCreation& creation);

}  // namespace hisnet::codegen::testing
