#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace hisnet::codegen {

/// Multivariate Horner rewrite by greedy factoring: returns an expression equal to `e`
/// (expand(horner(e, order) - e) == 0) that needs far fewer multiplications when lowered.
///
/// `e` is expanded and split into monomials in the symbols of `order` (factors that are not
/// non-negative integer powers of those symbols, e.g. other symbols or 1/x, stay in the
/// coefficient; monomials with equal exponents are collected). Then, recursively, the symbol that
/// occurs in the most monomials is factored out with its smallest exponent m:
/// p = x^m * q + r. Ties go to the symbol that comes first in `order`. The result depends only
/// on the set of monomials and on `order`, not on GiNaC's term order.
///
///     horner(expand(1 + x + x^2 + x^3), {x}) == 1 + x*(1 + x*(1 + x))
GiNaC::ex horner(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& order);

}  // namespace hisnet::codegen
