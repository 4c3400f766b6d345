#include "symbolic/rational_function.h"

#include <algorithm>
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

std::complex<double> evaluate(const RationalFunction& f, const SymbolTable& symbols,
                              const std::map<std::string, double>& values, std::complex<double> s) {
  GiNaC::exmap m;
  for (const auto& name : symbols_of(f)) {
    auto it = values.find(name);
    if (it == values.end()) {
      throw ValueError("parameter '" + name + "' has no value; bind it with --set " + name +
                       "=VALUE");
    }
    m[symbols.at(name)] = GiNaC::numeric(it->second);
  }
  m[symbols.s()] = GiNaC::numeric(s.real()) + GiNaC::I * GiNaC::numeric(s.imag());
  const GiNaC::ex dv = GiNaC::evalf(f.den.subs(m));
  const GiNaC::ex nv = GiNaC::evalf(f.num.subs(m));
  if (!GiNaC::is_a<GiNaC::numeric>(dv) || !GiNaC::is_a<GiNaC::numeric>(nv)) {
    throw InternalError("evaluation did not give a number (this is a bug)");
  }
  const auto& dn = GiNaC::ex_to<GiNaC::numeric>(dv);
  const auto& nn = GiNaC::ex_to<GiNaC::numeric>(nv);
  const std::complex<double> d(dn.real().to_double(), dn.imag().to_double());
  const std::complex<double> n(nn.real().to_double(), nn.imag().to_double());
  if (d == 0.0) {
    std::ostringstream os;
    os << "s = " << s.real() << (s.imag() < 0 ? "" : "+") << s.imag()
       << "j is a pole: the denominator vanishes there";
    throw SingularNetworkError(os.str());
  }
  return n / d;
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
