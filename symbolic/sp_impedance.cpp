#include "symbolic/sp_impedance.h"

#include <utility>
#include <vector>

#include "network/errors.h"

namespace hisnet::symbolic {

RationalFunction element_impedance(ElementKind kind, const GiNaC::ex& value, const GiNaC::ex& s) {
  switch (kind) {
    case ElementKind::Resistance:
      return {value, 1};
    case ElementKind::Inertance:
      return {value * s, 1};
    case ElementKind::Compliance:
      return {1, value * s};
  }
  return {0, 1};
}

namespace {

// Size of an expanded polynomial: its factors summed over its terms (a term C1*C2*s^2 counts
// 3), which bounds the work of the next product better than the term count alone.
std::size_t polynomial_size(const GiNaC::ex& e) {
  const auto term_size = [](const GiNaC::ex& t) -> std::size_t {
    return GiNaC::is_a<GiNaC::mul>(t) ? t.nops() : 1;
  };
  if (!GiNaC::is_a<GiNaC::add>(e)) return term_size(e);
  std::size_t size = 0;
  for (const auto& t : e) size += term_size(t);
  return size;
}

void check_size(const GiNaC::ex& e, const SpNetwork& n) {
  if (polynomial_size(e) > kMaxSpImpedanceSize) {
    throw ValueError("the closed form of a " + std::to_string(n.size()) +
                     "-element part of the network has more than " +
                     std::to_string(kMaxSpImpedanceSize) +
                     " factors in its terms; the network is too large for the symbolic layer");
  }
}

// n_a/d_a + n_b/d_b over the common product, expanded.
std::pair<GiNaC::ex, GiNaC::ex> add_fractions(const std::pair<GiNaC::ex, GiNaC::ex>& a,
                                              const std::pair<GiNaC::ex, GiNaC::ex>& b,
                                              const SpNetwork& n) {
  std::pair<GiNaC::ex, GiNaC::ex> out{(a.first * b.second + b.first * a.second).expand(),
                                      (a.second * b.second).expand()};
  check_size(out.first, n);
  check_size(out.second, n);
  return out;
}

// Unreduced num/den pair; reduction happens once, at the top. Series: Z = Σ n_i/d_i; parallel:
// Z = 1/Σ (d_i/n_i). Either way the summands are added over a common product in a balanced
// tree of pairs, so that a group of k operands costs O(k log k) term operations (a running sum
// would copy the growing sum k times) and no expression nests deeper than the network.
RationalFunction compose(const SpNetwork& n, SymbolTable& symbols) {
  if (n.is_element()) return element_impedance(n.kind(), symbols.get(n.name()), symbols.s());
  const bool series = n.type() == SpNetwork::Type::Series;
  std::vector<std::pair<GiNaC::ex, GiNaC::ex>> terms;
  terms.reserve(n.parts().size());
  for (const auto& p : n.parts()) {
    const RationalFunction z = compose(p, symbols);
    terms.emplace_back(series ? z.num : z.den, series ? z.den : z.num);
  }
  while (terms.size() > 1) {
    std::vector<std::pair<GiNaC::ex, GiNaC::ex>> next;
    next.reserve((terms.size() + 1) / 2);
    for (size_t i = 0; i + 1 < terms.size(); i += 2) {
      next.push_back(add_fractions(terms[i], terms[i + 1], n));
    }
    if (terms.size() % 2 == 1) next.push_back(terms.back());
    terms = std::move(next);
  }
  const auto& [top, bottom] = terms.front();
  if (series) return {top, bottom};
  return {bottom, top};
}

}  // namespace

RationalFunction sp_impedance(const SpNetwork& network, SymbolTable& symbols) {
  const RationalFunction raw = compose(network, symbols);
  return make_rational(raw.num, raw.den);
}

}  // namespace hisnet::symbolic
