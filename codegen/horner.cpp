#include "codegen/horner.h"

#include <limits>
#include <map>
#include <utility>

#include "codegen/horner_scheme.h"

namespace hisnet::codegen {
namespace internal {

std::vector<Monomial> split_monomials(const GiNaC::ex& expanded,
                                      const std::vector<GiNaC::symbol>& order) {
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> index;  // lookup only
  for (std::size_t i = 0; i < order.size(); ++i) index.emplace(order[i], static_cast<int>(i));
  // Keyed by exponent vector, so the result is independent of GiNaC's term order (the
  // coefficient sums are canonical GiNaC sums).
  std::map<std::vector<int>, GiNaC::ex> collected;
  auto add_term = [&](const GiNaC::ex& term) {
    std::vector<int> exponents(order.size(), 0);
    GiNaC::ex coefficient = 1;
    auto add_factor = [&](const GiNaC::ex& f) {
      if (auto it = index.find(f); it != index.end()) {
        ++exponents[it->second];
        return;
      }
      if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1))) {
        auto it = index.find(f.op(0));
        const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
        if (it != index.end() && n.is_pos_integer() && n <= std::numeric_limits<int>::max() / 2) {
          exponents[it->second] += n.to_int();
          return;
        }
      }
      coefficient *= f;
    };
    if (GiNaC::is_a<GiNaC::mul>(term)) {
      for (std::size_t i = 0; i < term.nops(); ++i) add_factor(term.op(i));
    } else {
      add_factor(term);
    }
    auto [it, inserted] = collected.try_emplace(std::move(exponents), coefficient);
    if (!inserted) it->second += coefficient;
  };
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (std::size_t i = 0; i < expanded.nops(); ++i) add_term(expanded.op(i));
  } else {
    add_term(expanded);
  }
  std::vector<Monomial> monomials;
  for (auto& [exponents, coefficient] : collected) {
    if (!coefficient.is_zero()) monomials.push_back({exponents, coefficient});
  }
  return monomials;
}

}  // namespace internal

namespace {

// horner_scheme() builder producing GiNaC expressions.
struct GinacBuilder {
  const std::vector<GiNaC::symbol>& order;

  GiNaC::ex zero() const { return 0; }
  GiNaC::ex monomial(const internal::Monomial& m) const {
    GiNaC::ex result = m.coefficient;
    for (std::size_t v = 0; v < order.size(); ++v) {
      if (m.exponents[v] > 0) result *= GiNaC::pow(order[v], m.exponents[v]);
    }
    return result;
  }
  GiNaC::ex power(int variable, int exponent) const {
    return GiNaC::pow(order[variable], exponent);
  }
  GiNaC::ex product(const GiNaC::ex& a, const GiNaC::ex& b) const { return a * b; }
  GiNaC::ex sum(const std::vector<GiNaC::ex>& summands) const {
    GiNaC::ex result = 0;
    for (const GiNaC::ex& s : summands) result += s;
    return result;
  }
};

}  // namespace

GiNaC::ex horner(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& order) {
  GinacBuilder builder{order};
  return internal::horner_scheme(internal::split_monomials(e.expand(), order), order.size(),
                                 builder);
}

}  // namespace hisnet::codegen
