#include "symbolic/polynomial_form.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

#include "network/element.h"
#include "network/errors.h"

namespace hisnet::symbolic {

int Monomial::degree_in(const std::string& name) const {
  for (const auto& [n, e] : powers) {
    if (n == name) return e;
  }
  return 0;
}

int Monomial::total_degree() const {
  int d = 0;
  for (const auto& p : powers) d += p.second;
  return d;
}

namespace {

void add_factor(const GiNaC::ex& f, Monomial& m) {
  if (GiNaC::is_a<GiNaC::numeric>(f)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(f);
    if (!n.is_rational()) {
      throw ValueError("polynomial has a non-rational coefficient " + [&] {
        std::ostringstream os;
        os << f;
        return os.str();
      }());
    }
    m.coefficient *= n;
    return;
  }
  if (GiNaC::is_a<GiNaC::symbol>(f)) {
    m.powers.emplace_back(GiNaC::ex_to<GiNaC::symbol>(f).get_name(), 1);
    return;
  }
  if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::symbol>(f.op(0)) &&
      GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer()) {
    m.powers.emplace_back(GiNaC::ex_to<GiNaC::symbol>(f.op(0)).get_name(),
                          GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int());
    return;
  }
  std::ostringstream os;
  os << f;
  throw ValueError("not a polynomial term: " + os.str());
}

Monomial lower_term(const GiNaC::ex& t) {
  Monomial m{GiNaC::numeric(1), {}};
  if (GiNaC::is_a<GiNaC::mul>(t)) {
    for (size_t i = 0; i < t.nops(); ++i) add_factor(t.op(i), m);
  } else {
    add_factor(t, m);
  }
  std::sort(m.powers.begin(), m.powers.end(),
            [](const auto& a, const auto& b) { return natural_less(a.first, b.first); });
  // Merge repeated symbols (cannot happen for expanded GiNaC output, but be safe).
  std::vector<std::pair<std::string, int>> merged;
  for (const auto& p : m.powers) {
    if (!merged.empty() && merged.back().first == p.first) {
      merged.back().second += p.second;
    } else {
      merged.push_back(p);
    }
  }
  m.powers = std::move(merged);
  return m;
}

// Terms first by power of s (descending), then total degree (descending), then powers
// lexicographically by name (natural order, higher exponent first).
bool term_before(const Monomial& a, const Monomial& b) {
  const int sa = a.degree_in("s"), sb = b.degree_in("s");
  if (sa != sb) return sa > sb;
  const int ta = a.total_degree(), tb = b.total_degree();
  if (ta != tb) return ta > tb;
  const size_t n = std::min(a.powers.size(), b.powers.size());
  for (size_t i = 0; i < n; ++i) {
    if (a.powers[i].first != b.powers[i].first) {
      return natural_less(a.powers[i].first, b.powers[i].first);
    }
    if (a.powers[i].second != b.powers[i].second) return a.powers[i].second > b.powers[i].second;
  }
  return a.powers.size() > b.powers.size();
}

std::string numeric_text(const GiNaC::numeric& n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

}  // namespace

PolynomialForm PolynomialForm::from_ex(const GiNaC::ex& e) {
  PolynomialForm out;
  const GiNaC::ex x = e.expand();
  if (x.is_zero()) return out;
  std::vector<Monomial> raw;
  if (GiNaC::is_a<GiNaC::add>(x)) {
    for (size_t i = 0; i < x.nops(); ++i) raw.push_back(lower_term(x.op(i)));
  } else {
    raw.push_back(lower_term(x));
  }
  std::sort(raw.begin(), raw.end(), term_before);
  // Combine equal monomials (GiNaC already did; keeps the form canonical regardless).
  for (auto& m : raw) {
    if (!out.terms_.empty() && out.terms_.back().powers == m.powers) {
      out.terms_.back().coefficient += m.coefficient;
      if (out.terms_.back().coefficient.is_zero()) out.terms_.pop_back();
    } else {
      out.terms_.push_back(std::move(m));
    }
  }
  return out;
}

int PolynomialForm::degree_in(const std::string& name) const {
  int d = 0;
  for (const auto& t : terms_) d = std::max(d, t.degree_in(name));
  return d;
}

std::string PolynomialForm::to_string() const {
  if (terms_.empty()) return "0";
  std::string out;
  bool first = true;
  for (const auto& t : terms_) {
    GiNaC::numeric c = t.coefficient;
    const bool negative = c.is_negative();
    if (negative) c = -c;
    if (first) {
      if (negative) out += "-";
    } else {
      out += negative ? " - " : " + ";
    }
    first = false;
    std::string body;
    for (const auto& [name, e] : t.powers) {
      if (!body.empty()) body += "*";
      body += name;
      if (e != 1) body += "^" + std::to_string(e);
    }
    if (body.empty()) {
      out += numeric_text(c);
    } else if (c == 1) {
      out += body;
    } else {
      out += numeric_text(c) + "*" + body;
    }
  }
  return out;
}

std::string latex_symbol(const std::string& name) {
  const auto underscore = name.find('_');
  if (underscore != std::string::npos && underscore + 1 < name.size()) {
    return name.substr(0, underscore) + "_{" + name.substr(underscore + 1) + "}";
  }
  size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  if (digits > 0 && digits < name.size()) {
    return name.substr(0, digits) + "_{" + name.substr(digits) + "}";
  }
  return name;
}

std::string PolynomialForm::to_latex() const {
  if (terms_.empty()) return "0";
  std::string out;
  bool first = true;
  for (const auto& t : terms_) {
    GiNaC::numeric c = t.coefficient;
    const bool negative = c.is_negative();
    if (negative) c = -c;
    if (first) {
      if (negative) out += "-";
    } else {
      out += negative ? " - " : " + ";
    }
    first = false;
    std::string body;
    for (const auto& [name, e] : t.powers) {
      if (!body.empty()) body += " ";
      body += latex_symbol(name);
      if (e != 1) body += "^{" + std::to_string(e) + "}";
    }
    std::string coef;
    if (c.is_integer()) {
      coef = numeric_text(c);
    } else {
      coef = "\\frac{" + numeric_text(c.numer()) + "}{" + numeric_text(c.denom()) + "}";
    }
    if (body.empty()) {
      out += coef;
    } else if (c == 1) {
      out += body;
    } else {
      out += coef + " " + body;
    }
  }
  return out;
}

}  // namespace hisnet::symbolic
