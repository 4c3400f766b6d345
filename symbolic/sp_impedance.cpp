#include "symbolic/sp_impedance.h"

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

// Unreduced num/den pair; reduction happens once, at the top.
RationalFunction compose(const SpNetwork& n, SymbolTable& symbols) {
  if (n.is_element()) return element_impedance(n.kind(), symbols.get(n.name()), symbols.s());
  std::vector<RationalFunction> parts;
  for (const auto& p : n.parts()) parts.push_back(compose(p, symbols));
  // Series: Z = Σ n_i/d_i. Parallel: Z = 1/Σ (d_i/n_i). Either way one common product.
  const bool series = n.type() == SpNetwork::Type::Series;
  GiNaC::ex top = 0, bottom = 1;
  for (size_t i = 0; i < parts.size(); ++i) {
    const GiNaC::ex a = series ? parts[i].num : parts[i].den;
    GiNaC::ex term = a;
    for (size_t j = 0; j < parts.size(); ++j) {
      if (j != i) term *= series ? parts[j].den : parts[j].num;
    }
    top += term;
    bottom *= series ? parts[i].den : parts[i].num;
  }
  if (series) return {top.expand(), bottom.expand()};
  return {bottom.expand(), top.expand()};
}

}  // namespace

RationalFunction sp_impedance(const SpNetwork& network, SymbolTable& symbols) {
  const RationalFunction raw = compose(network, symbols);
  return make_rational(raw.num, raw.den);
}

}  // namespace hisnet::symbolic
