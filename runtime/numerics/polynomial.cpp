#include "runtime/numerics/polynomial.h"

#include <algorithm>
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace hisnet::runtime {

int degree(const Polynomial& p) {
  for (std::size_t i = p.size(); i > 0; --i) {
    if (p[i - 1] != 0.0) return static_cast<int>(i - 1);
  }
  return -1;
}

Polynomial trimmed(const Polynomial& p) {
  return Polynomial(p.begin(), p.begin() + (degree(p) + 1));
}

std::complex<double> evaluate(const Polynomial& p, std::complex<double> s) {
  std::complex<double> value = 0.0;
  for (std::size_t i = p.size(); i > 0; --i) value = value * s + p[i - 1];
  return value;
}

Polynomial add(const Polynomial& a, const Polynomial& b) {
  Polynomial out(std::max(a.size(), b.size()), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) out[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) out[i] += b[i];
  return out;
}

Polynomial multiply(const Polynomial& a, const Polynomial& b) {
  if (a.empty() || b.empty()) return {};
  Polynomial out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) out[i + j] += a[i] * b[j];
  }
  return out;
}

Polynomial scaled(const Polynomial& p, double factor) {
  Polynomial out(p);
  for (double& c : out) c *= factor;
  return out;
}

PolynomialDivision divide(const Polynomial& num, const Polynomial& den) {
  const int dd = degree(den);
  if (dd < 0) throw std::invalid_argument("polynomial division by the zero polynomial");
  Polynomial remainder = trimmed(num);
  const int dn = degree(remainder);
  if (dn < dd) return {{}, remainder};
  Polynomial quotient(static_cast<std::size_t>(dn - dd + 1), 0.0);
  const double lead = den[static_cast<std::size_t>(dd)];
  for (int k = dn - dd; k >= 0; --k) {
    const double q = remainder[static_cast<std::size_t>(k + dd)] / lead;
    quotient[static_cast<std::size_t>(k)] = q;
    for (int j = 0; j <= dd; ++j) {
      remainder[static_cast<std::size_t>(k + j)] -= q * den[static_cast<std::size_t>(j)];
    }
    remainder[static_cast<std::size_t>(k + dd)] = 0.0;  // exact by construction
  }
  remainder.resize(static_cast<std::size_t>(dd));
  return {quotient, remainder};
}

}  // namespace hisnet::runtime
