#include "symbolic/polynomial_in_s.h"

#include <algorithm>
#include <functional>
#include <map>

#include "network/errors.h"

namespace hisnet::symbolic {

namespace {
bool identically_zero(const GiNaC::ex& e) { return e.is_zero(); }
}  // namespace

PolynomialInS::PolynomialInS(std::vector<GiNaC::ex> coefficients) : c_(std::move(coefficients)) {
  trim();
}

PolynomialInS PolynomialInS::from_ex(const GiNaC::ex& e, const GiNaC::symbol& s) {
  const GiNaC::ex x = e.expand();
  const int d = x.degree(s);
  if (x.ldegree(s) < 0) throw ValueError("expression is not polynomial in s");
  std::vector<GiNaC::ex> c;
  for (int k = 0; k <= d; ++k) c.push_back(x.coeff(s, k));
  return PolynomialInS(std::move(c));
}

void PolynomialInS::trim() {
  while (!c_.empty() && identically_zero(c_.back())) c_.pop_back();
}

int PolynomialInS::degree() const { return static_cast<int>(c_.size()) - 1; }

GiNaC::ex PolynomialInS::coefficient(int k) const {
  if (k < 0 || k >= static_cast<int>(c_.size())) return 0;
  return c_[static_cast<size_t>(k)];
}

GiNaC::ex PolynomialInS::to_ex(const GiNaC::ex& s) const {
  GiNaC::ex out = 0;
  for (size_t k = c_.size(); k-- > 0;) out = out * s + c_[k];
  return out;
}

PolynomialInS PolynomialInS::padded(size_t n) const {
  if (c_.size() > n) throw InternalError("polynomial degree exceeds the padded size (a bug)");
  PolynomialInS out;
  out.c_ = c_;
  out.c_.resize(n, GiNaC::ex(0));
  return out;
}

}  // namespace hisnet::symbolic
