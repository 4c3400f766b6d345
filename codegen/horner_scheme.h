#pragma once
/// \file
/// Internal to codegen/: the greedy multivariate Horner scheme, written once over an abstract
/// builder so that horner() (building GiNaC expressions) and lower() with LowerOptions::horner
/// (building the IR's term DAG directly, without GiNaC re-normalising every partial sum)
/// evaluate exactly the same scheme.

#include <ginac/ginac.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace hisnet::codegen::internal {

/// coefficient * prod_v order[v]^exponents[v]
struct Monomial {
  std::vector<int> exponents;
  GiNaC::ex coefficient;
};

/// Expands nothing: splits the (already expanded) `e` into monomials in the symbols of `order`.
/// Factors that are not positive integer powers of those symbols stay in the coefficient;
/// monomials with equal exponents are collected. The result is sorted by exponent vector, so it
/// does not depend on GiNaC's term order.
std::vector<Monomial> split_monomials(const GiNaC::ex& expanded,
                                      const std::vector<GiNaC::symbol>& order);

/// Builds the greedy Horner form of `terms`. Builder provides:
///   Value zero();
///   Value monomial(const Monomial&);
///   Value power(int variable, int exponent);      // order[variable]^exponent, exponent >= 1
///   Value product(Value a, Value b);
///   Value sum(std::vector<Value>);                // at least two summands
/// At each step the variable occurring in the most monomials (ties: the first in the order) is
/// factored out with its smallest exponent m: p = x^m * q + r. A variable occurring in at most
/// one monomial is never factored out.
template <class Builder>
auto horner_scheme(std::vector<Monomial> terms, std::size_t num_variables, Builder& b)
    -> decltype(b.zero()) {
  using Value = decltype(b.zero());
  if (terms.empty()) return b.zero();
  if (terms.size() == 1) return b.monomial(terms.front());
  int best = -1;
  int best_count = 1;
  for (std::size_t v = 0; v < num_variables; ++v) {
    const int count = static_cast<int>(std::count_if(
        terms.begin(), terms.end(), [v](const Monomial& m) { return m.exponents[v] > 0; }));
    if (count > best_count) {
      best = static_cast<int>(v);
      best_count = count;
    }
  }
  if (best < 0) {
    std::vector<Value> summands;
    summands.reserve(terms.size());
    for (const Monomial& m : terms) summands.push_back(b.monomial(m));
    return b.sum(std::move(summands));
  }
  int min_exponent = std::numeric_limits<int>::max();
  for (const Monomial& m : terms) {
    if (m.exponents[best] > 0) min_exponent = std::min(min_exponent, m.exponents[best]);
  }
  std::vector<Monomial> with;
  std::vector<Monomial> without;
  for (Monomial& m : terms) {
    if (m.exponents[best] > 0) {
      m.exponents[best] -= min_exponent;
      with.push_back(std::move(m));
    } else {
      without.push_back(std::move(m));
    }
  }
  Value factored =
      b.product(b.power(best, min_exponent), horner_scheme(std::move(with), num_variables, b));
  if (without.empty()) return factored;
  std::vector<Value> summands;
  summands.push_back(std::move(factored));
  summands.push_back(horner_scheme(std::move(without), num_variables, b));
  return b.sum(std::move(summands));
}

}  // namespace hisnet::codegen::internal
