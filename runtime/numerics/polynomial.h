#pragma once
/// \file
/// Real polynomials as coefficient vectors in ascending powers of s: {c0, c1, c2} = c0 + c1 s + c2
/// s^2.

#include <complex>
#include <vector>

namespace hisnet::runtime {

using Polynomial = std::vector<double>;

/// Degree ignoring trailing exact zeros; -1 for the zero polynomial.
int degree(const Polynomial& p);

/// Copy without trailing exact zeros (the zero polynomial becomes {}).
Polynomial trimmed(const Polynomial& p);

/// p(s) by Horner's rule.
std::complex<double> evaluate(const Polynomial& p, std::complex<double> s);

Polynomial add(const Polynomial& a, const Polynomial& b);
Polynomial multiply(const Polynomial& a, const Polynomial& b);
Polynomial scaled(const Polynomial& p, double factor);

/// num = quotient * den + remainder with degree(remainder) < degree(den). den must be nonzero.
struct PolynomialDivision {
  Polynomial quotient;
  Polynomial remainder;
};
PolynomialDivision divide(const Polynomial& num, const Polynomial& den);

}  // namespace hisnet::runtime
