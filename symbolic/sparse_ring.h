#pragma once
/// \file
/// SparsePolynomial (sparse_polynomial.h) as a coefficient ring for ring_polynomial.h and
/// half_car_derivation.h, with the registry that names its variables and the conversions to and
/// from GiNaC. It expands every product exactly like `(a*b).expand()` in GiNaC, without GiNaC's
/// per-term objects, symbol comparisons and memory allocations, so the fully expanded half-car
/// closed form (CoefficientForm::Expanded) is much faster.

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "network/errors.h"
#include "symbolic/sparse_polynomial.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

/// A GiNaC expression the sparse ring cannot hold: not a polynomial, a coefficient that is not
/// an int64 integer (e.g. 1/2), a symbol from another SymbolTable or the Laplace variable s, or
/// more than 32 variables. Callers catch it and keep the computation in GiNaC.
class SparseNotRepresentableError : public InternalError {
 public:
  using InternalError::InternalError;
};

class SparseRing {
 public:
  using Value = SparsePolynomial;

  /// Variables are the symbols of `symbols` (not s), indexed in order of first use.
  explicit SparseRing(SymbolTable& symbols) : table_(symbols) {}

  Value zero() const { return {}; }
  Value one() const { return Value::constant(1); }
  Value constant(int c) const { return Value::constant(c); }
  Value add(const Value& a, const Value& b) const { return a + b; }
  Value sub(const Value& a, const Value& b) const { return a - b; }
  Value mul(const Value& a, const Value& b) const { return a * b; }
  Value neg(const Value& a) const { return -a; }
  bool is_zero(const Value& a) const { return a.is_zero(); }
  /// The variable with this name; creates the symbol in the table on first use.
  Value symbol(const std::string& name) { return Value::variable(index(name)); }

  /// Index of the named variable, registered on first use; throws SparseNotRepresentableError
  /// when all SparseMonomial::kMaxVariables indices are taken.
  int index(const std::string& name);
  /// Variable names by index.
  const std::vector<std::string>& variables() const { return names_; }

  /// A polynomial with integer coefficients in symbols of the table, in any arrangement
  /// (expanded or not); throws SparseNotRepresentableError for anything else and
  /// SparseOverflowError when expanding it leaves the int64 range.
  Value from_ex(const GiNaC::ex& e);
  /// The same polynomial as an expanded GiNaC sum of products of powers of the table's symbols.
  GiNaC::ex to_ex(const Value& p);

 private:
  const GiNaC::ex& exponent(int e);            // the numeric e
  GiNaC::ex coefficient(std::int64_t c);       // the numeric c, shared when small
  const GiNaC::ex& power(int index, int e);    // symbol^e
  GiNaC::ex product(const SparseMonomial& m);  // the monomial (not 1) as a GiNaC product

  SymbolTable& table_;
  std::vector<std::string> names_;
  GiNaC::exvector symbols_;  // [index]
  std::map<std::string, int> index_;
  std::vector<GiNaC::exvector> powers_;  // [index][exponent], built on demand
  GiNaC::exvector exponents_;
  GiNaC::exvector small_;  // the numerics -64..64
  // One GiNaC object per distinct monomial: coefficients of s share most of their monomials.
  std::unordered_map<SparseMonomial, GiNaC::ex, SparseMonomialHash> products_;
};

}  // namespace hisnet::symbolic
