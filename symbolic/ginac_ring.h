#pragma once
/// \file
/// GiNaC expressions as the coefficient ring (and field) of the ring-generic derivations
/// (half_car_derivation.h, half_car_state_space_derivation.h; concept in ring_polynomial.h).
/// Products of sums stay unexpanded: the results are DAGs of shared sub-expressions.

#include <ginac/ginac.h>

#include <string>

#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

struct GinacRing {
  using Value = GiNaC::ex;
  SymbolTable& table;
  Value zero() const { return 0; }
  Value one() const { return 1; }
  Value constant(int c) const { return c; }
  Value add(const Value& a, const Value& b) const { return a + b; }
  Value sub(const Value& a, const Value& b) const { return a - b; }
  Value mul(const Value& a, const Value& b) const { return a * b; }
  Value div(const Value& a, const Value& b) const { return a / b; }
  Value neg(const Value& a) const { return -a; }
  bool is_zero(const Value& a) const { return a.is_zero(); }
  Value symbol(const std::string& name) { return table.get(name); }
};

}  // namespace hisnet::symbolic
