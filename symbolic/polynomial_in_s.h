#pragma once
/// \file
/// A polynomial in s with GiNaC coefficients, kept unexpanded (products of sums stay shared
/// sub-expressions): the closed-form results of the half-car derivation. The arithmetic lives in
/// ring_polynomial.h.

#include <ginac/ginac.h>

#include <vector>

namespace hisnet::symbolic {

class PolynomialInS {
 public:
  PolynomialInS() = default;
  /// Coefficients in ascending powers of s.
  explicit PolynomialInS(std::vector<GiNaC::ex> coefficients);
  static PolynomialInS constant(const GiNaC::ex& c) { return PolynomialInS({c}); }
  /// Collects an expression that is polynomial in s.
  static PolynomialInS from_ex(const GiNaC::ex& e, const GiNaC::symbol& s);

  const std::vector<GiNaC::ex>& coefficients() const { return c_; }
  /// Index of the highest coefficient that is not identically zero; -1 for the zero polynomial.
  int degree() const;
  bool is_zero() const { return degree() < 0; }
  GiNaC::ex coefficient(int k) const;
  GiNaC::ex to_ex(const GiNaC::ex& s) const;

  /// Coefficients padded with zeros (or checked to be zero) to exactly `n` entries.
  PolynomialInS padded(size_t n) const;

 private:
  void trim();
  std::vector<GiNaC::ex> c_;
};

}  // namespace hisnet::symbolic
