#include "symbolic/rational_function.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "network/element.h"
#include "network/errors.h"
#include "symbolic/polynomial_form.h"

namespace hisnet::symbolic {

namespace {

GiNaC::numeric coefficient_scale(const PolynomialForm& a, const PolynomialForm& b) {
  GiNaC::numeric lcm_den(1), gcd_num(0);
  for (const auto* p : {&a, &b}) {
    for (const auto& t : p->terms()) {
      lcm_den = GiNaC::lcm(lcm_den, t.coefficient.denom());
    }
  }
  for (const auto* p : {&a, &b}) {
    for (const auto& t : p->terms()) {
      gcd_num = GiNaC::gcd(gcd_num, (t.coefficient * lcm_den).numer());
    }
  }
  if (gcd_num.is_zero()) return GiNaC::numeric(1);
  return lcm_den / gcd_num;
}

}  // namespace

RationalFunction make_rational(const GiNaC::ex& num, const GiNaC::ex& den) {
  if (den.expand().is_zero()) {
    throw SingularNetworkError("the impedance's denominator is identically zero");
  }
  // Both are polynomials: one gcd with cofactors is cheaper than normal() of the quotient.
  const GiNaC::ex en = num.expand(), ed = den.expand();
  GiNaC::ex n, d;
  if (en.info(GiNaC::info_flags::polynomial) && ed.info(GiNaC::info_flags::polynomial)) {
    GiNaC::gcd(en, ed, &n, &d);
    n = n.expand();
    d = d.expand();
  } else {
    const GiNaC::ex nd = GiNaC::normal(num / den).numer_denom();
    n = nd.op(0).expand();
    d = nd.op(1).expand();
  }
  const PolynomialForm pn = PolynomialForm::from_ex(n), pd = PolynomialForm::from_ex(d);
  GiNaC::numeric scale = coefficient_scale(pn, pd);
  if (!pd.terms().empty() && pd.terms().front().coefficient.is_negative()) scale = -scale;
  return {(n * scale).expand(), (d * scale).expand()};
}

bool equivalent(const RationalFunction& a, const RationalFunction& b) {
  return GiNaC::normal(a.num * b.den - b.num * a.den).is_zero();
}

namespace {

// The exact rational value of a finite double: mantissa * 2^exponent.
GiNaC::numeric exact(double x) {
  if (x == 0) return GiNaC::numeric(0);
  int e = 0;
  const double m = std::frexp(x, &e);  // x = m 2^e, 0.5 <= |m| < 1
  const GiNaC::numeric mantissa(static_cast<long>(std::ldexp(m, 53)));
  e -= 53;
  const GiNaC::numeric two(2);
  return e >= 0 ? mantissa * GiNaC::pow(two, GiNaC::numeric(e))
                : mantissa / GiNaC::pow(two, GiNaC::numeric(-e));
}

std::string values_text(const std::map<std::string, double>& values,
                        const std::vector<std::string>& names) {
  std::ostringstream os;
  for (const auto& n : names) os << (os.tellp() > 0 ? ", " : "") << n << " = " << values.at(n);
  return os.str();
}

// The nearest double of an exact real; ValueError when it is beyond the double range.
double to_double(const GiNaC::numeric& x, const std::function<std::string()>& context) {
  if (x.is_zero()) return 0.0;
  const GiNaC::numeric ax = GiNaC::abs(x);
  if (ax > exact(std::numeric_limits<double>::max())) {
    throw ValueError(context() + " exceeds the largest double (1.8e308)");
  }
  if (ax < exact(std::numeric_limits<double>::min())) {  // subnormal: scale into range
    const GiNaC::numeric scaled = x * GiNaC::pow(GiNaC::numeric(2), GiNaC::numeric(1074));
    return std::ldexp(scaled.to_double(), -1074);
  }
  return x.to_double();
}

}  // namespace

std::complex<double> evaluate(const RationalFunction& f, const SymbolTable& symbols,
                              const std::map<std::string, double>& values, std::complex<double> s) {
  GiNaC::exmap m;
  const std::vector<std::string> names = symbols_of(f);
  for (const auto& name : names) {
    auto it = values.find(name);
    if (it == values.end()) {
      throw ValueError("parameter '" + name + "' has no value; bind it with --set " + name +
                       "=VALUE");
    }
    if (!std::isfinite(it->second)) {
      throw ValueError("parameter '" + name + "' has the value " + std::to_string(it->second) +
                       "; a value must be finite");
    }
    m[symbols.at(name)] = exact(it->second);
  }
  if (!std::isfinite(s.real()) || !std::isfinite(s.imag())) {
    throw ValueError("s must be a finite complex number");
  }
  // Exact rational arithmetic: no overflow or underflow (CLN's "floating point underflow."
  // from double-float arithmetic) for any finite values; only the quotient is rounded.
  m[symbols.s()] = exact(s.real()) + GiNaC::I * exact(s.imag());
  const GiNaC::ex dv = f.den.subs(m);
  const GiNaC::ex nv = f.num.subs(m);
  if (!GiNaC::is_a<GiNaC::numeric>(dv) || !GiNaC::is_a<GiNaC::numeric>(nv)) {
    throw InternalError("evaluation did not give a number (this is a bug)");
  }
  const auto& dn = GiNaC::ex_to<GiNaC::numeric>(dv);
  if (dn.is_zero()) {
    std::ostringstream os;
    os << "s = " << s.real() << (s.imag() < 0 ? "" : "+") << s.imag()
       << "j is a pole: the denominator vanishes there";
    throw SingularNetworkError(os.str());
  }
  const GiNaC::numeric q = GiNaC::ex_to<GiNaC::numeric>(nv) / dn;
  const auto context = [&] {
    std::ostringstream os;
    os << "the value at s = " << s.real() << (s.imag() < 0 ? "" : "+") << s.imag() << "j with "
       << values_text(values, names);
    return os.str();
  };
  return {to_double(q.real(), context), to_double(q.imag(), context)};
}

RationalLimit limit(const RationalFunction& f, const GiNaC::symbol& x, ValueLimit to) {
  // Leading behaviour in x: lowest powers as x → 0, highest as x → ∞.
  const bool zero = to == ValueLimit::Zero;
  const int dn = zero ? f.num.ldegree(x) : f.num.degree(x);
  const int dd = zero ? f.den.ldegree(x) : f.den.degree(x);
  const GiNaC::ex cn = f.num.coeff(x, dn), cd = f.den.coeff(x, dd);
  const bool vanishes = zero ? dn > dd : dn < dd;
  const bool blows_up = zero ? dn < dd : dn > dd;
  if (blows_up) return {RationalLimit::Kind::Infinite, {}};
  if (vanishes) return {RationalLimit::Kind::Finite, {GiNaC::ex(0), GiNaC::ex(1)}};
  return {RationalLimit::Kind::Finite, make_rational(cn, cd)};
}

std::vector<std::string> symbols_of(const RationalFunction& f) {
  std::set<std::string> names;
  for (const auto& e : {f.num, f.den}) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (GiNaC::is_a<GiNaC::symbol>(*it)) {
        const std::string n = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
        if (n != "s") names.insert(n);
      }
    }
  }
  std::vector<std::string> out(names.begin(), names.end());
  std::sort(out.begin(), out.end(),
            [](const std::string& a, const std::string& b) { return natural_less(a, b); });
  return out;
}

}  // namespace hisnet::symbolic
