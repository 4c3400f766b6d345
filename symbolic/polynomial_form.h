#pragma once
/// \file
/// Our own ordered form of an expanded polynomial, lowered from GiNaC before anything is
/// printed. GiNaC's term order depends on symbol serials and hashes and may change from run to
/// run; this form sorts terms by powers of s (descending), then total degree (descending), then
/// symbol names (natural order), so printed text is byte-identical across runs and machines.

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

namespace hisnet::symbolic {

struct Monomial {
  GiNaC::numeric coefficient;
  /// (symbol name, exponent > 0), sorted by name; the Laplace variable is named "s".
  std::vector<std::pair<std::string, int>> powers;
  int degree_in(const std::string& name) const;
  int total_degree() const;
};

class PolynomialForm {
 public:
  /// Lowers an expanded (or expandable) polynomial; throws hisnet::ValueError when `e` is not a
  /// polynomial in its symbols with rational coefficients.
  static PolynomialForm from_ex(const GiNaC::ex& e);

  const std::vector<Monomial>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  int degree_in(const std::string& name) const;

  /// Plain text with '*' and '^', e.g. "C_A*R_a*s + 1"; "0" for the zero polynomial.
  std::string to_string() const;
  /// LaTeX, with subscripts for names such as R_a → R_{a}.
  std::string to_latex() const;

 private:
  std::vector<Monomial> terms_;
};

/// LaTeX for a symbol name: "C_A" → "C_{A}", "m_uL" → "m_{uL}", "R1" → "R_{1}".
std::string latex_symbol(const std::string& name);

}  // namespace hisnet::symbolic
