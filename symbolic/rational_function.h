#pragma once
/// \file
/// A rational function in s as coprime numerator/denominator polynomials whose coefficients are
/// polynomials in the parameter symbols. Canonical scaling: integer coefficients with no common
/// factor, and the denominator's first term (in PolynomialForm order) positive, so that equal
/// functions have identical numerator and denominator.

#include <ginac/ginac.h>

#include <complex>
#include <map>
#include <string>

#include "network/sp_network.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

struct RationalFunction {
  GiNaC::ex num;
  GiNaC::ex den;
  GiNaC::ex to_ex() const { return num / den; }
};

/// num/den reduced to lowest terms (one normal() call) and scaled canonically. Throws
/// SingularNetworkError when den is identically zero.
RationalFunction make_rational(const GiNaC::ex& num, const GiNaC::ex& den);

/// True when a and b are the same function: normal(a - b) == 0.
bool equivalent(const RationalFunction& a, const RationalFunction& b);

/// Value at complex s with every symbol bound. The substitution is exact (each double is a
/// rational number), so no intermediate overflows or underflows; only the result is rounded
/// (R1 = R2 = 1e308 in parallel gives 5e307, not inf/nan). Throws ValueError naming a missing
/// or non-finite symbol, or naming s and every value when the result is beyond the double
/// range; SingularNetworkError when s is a pole.
std::complex<double> evaluate(const RationalFunction& f, const SymbolTable& symbols,
                              const std::map<std::string, double>& values, std::complex<double> s);

/// The limit of f as symbol x → 0 or ∞ (other symbols generic).
struct RationalLimit {
  enum class Kind { Finite, Infinite } kind;
  RationalFunction value;  ///< set when Finite
};
RationalLimit limit(const RationalFunction& f, const GiNaC::symbol& x, ValueLimit to);

/// Every symbol name that occurs in f (s excluded), sorted.
std::vector<std::string> symbols_of(const RationalFunction& f);

}  // namespace hisnet::symbolic
