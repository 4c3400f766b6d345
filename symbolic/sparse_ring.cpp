#include "symbolic/sparse_ring.h"

#include <limits>
#include <sstream>
#include <utility>

namespace hisnet::symbolic {

namespace {

static_assert(sizeof(long) == sizeof(std::int64_t), "GiNaC::numeric(long) must hold an int64");

std::string text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

[[noreturn]] void not_representable(const GiNaC::ex& e, const std::string& why) {
  throw SparseNotRepresentableError("sparse polynomial: cannot represent " + text(e) + " (" + why +
                                    ")");
}

}  // namespace

int SparseRing::index(const std::string& name) {
  const auto it = index_.find(name);
  if (it != index_.end()) return it->second;
  const int k = static_cast<int>(names_.size());
  if (k >= SparseMonomial::kMaxVariables) {
    throw SparseNotRepresentableError("sparse polynomial: more than " +
                                      std::to_string(SparseMonomial::kMaxVariables) +
                                      " variables (" + name + ")");
  }
  symbols_.push_back(table_.get(name));  // the symbol to_ex() uses
  names_.push_back(name);
  index_.emplace(name, k);
  powers_.emplace_back();
  return k;
}

SparsePolynomial SparseRing::from_ex(const GiNaC::ex& e) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_integer()) not_representable(e, "not an integer");
    if (n < GiNaC::numeric(std::numeric_limits<long>::min()) ||
        n > GiNaC::numeric(std::numeric_limits<long>::max())) {
      not_representable(e, "outside the int64 range");
    }
    return SparsePolynomial::constant(n.to_long());
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const std::string& name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    if (name == "s" || !table_.contains(name) || !e.is_equal(table_.at(name))) {
      not_representable(e, "not a parameter symbol of this derivation's table");
    }
    return SparsePolynomial::variable(index(name));
  }
  if (GiNaC::is_exactly_a<GiNaC::add>(e)) {  // concatenate the terms, then sort and combine once
    std::vector<SparseTerm> terms;
    for (size_t k = 0; k < e.nops(); ++k) {
      const SparsePolynomial p = from_ex(e.op(k));
      terms.insert(terms.end(), p.terms().begin(), p.terms().end());
    }
    return SparsePolynomial::from_terms(std::move(terms));
  }
  if (GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    SparsePolynomial p = SparsePolynomial::constant(1);
    for (size_t k = 0; k < e.nops(); ++k) p = p * from_ex(e.op(k));
    return p;
  }
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    const GiNaC::ex& x = e.op(1);
    if (!GiNaC::is_exactly_a<GiNaC::numeric>(x) ||
        !GiNaC::ex_to<GiNaC::numeric>(x).is_nonneg_integer() ||
        GiNaC::ex_to<GiNaC::numeric>(x) > SparseMonomial::kMaxExponent) {
      not_representable(e, "exponent is not an integer in [0, 127]");
    }
    const SparsePolynomial base = from_ex(e.op(0));
    SparsePolynomial p = SparsePolynomial::constant(1);
    for (int k = GiNaC::ex_to<GiNaC::numeric>(x).to_int(); k > 0; --k) p = p * base;
    return p;
  }
  not_representable(e, "not a polynomial");
}

const GiNaC::ex& SparseRing::exponent(int e) {
  while (static_cast<int>(exponents_.size()) <= e) {
    exponents_.push_back(GiNaC::numeric(static_cast<int>(exponents_.size())));
  }
  return exponents_[static_cast<size_t>(e)];
}

const GiNaC::ex& SparseRing::power(int index, int e) {
  auto& row = powers_[static_cast<size_t>(index)];
  if (row.empty()) row.push_back(1);
  while (static_cast<int>(row.size()) <= e) {
    row.push_back(GiNaC::pow(symbols_[static_cast<size_t>(index)], static_cast<int>(row.size())));
  }
  return row[static_cast<size_t>(e)];
}

GiNaC::ex SparseRing::coefficient(std::int64_t c) {
  constexpr std::int64_t kCached = 64;  // most coefficients of the half car are small
  if (c < -kCached || c > kCached) return GiNaC::numeric(static_cast<long>(c));
  if (small_.empty()) {
    for (std::int64_t k = -kCached; k <= kCached; ++k) {
      small_.push_back(GiNaC::numeric(static_cast<long>(k)));
    }
  }
  return small_[static_cast<size_t>(c + kCached)];
}

GiNaC::ex SparseRing::product(const SparseMonomial& m) {
  GiNaC::epvector factors;
  int last = -1;
  for (int v = 0; v < static_cast<int>(names_.size()); ++v) {
    const int e = m.exponent(v);
    if (e == 0) continue;
    factors.emplace_back(symbols_[static_cast<size_t>(v)], exponent(e));
    last = v;
  }
  if (factors.size() == 1) return power(last, m.exponent(last));
  return GiNaC::dynallocate<GiNaC::mul>(std::move(factors));
}

// GiNaC's canonical form of an expanded polynomial is an add of pairs (rest, numeric
// coefficient) plus a numeric constant, each rest a symbol, a power of one symbol, or a mul of
// pairs (symbol, numeric exponent); GiNaC's constructors still sort and check them. Building those
// pairs directly, on the heap (dynallocate), spares GiNaC splitting every coefficient off a product
// again and copying each object once more.
GiNaC::ex SparseRing::to_ex(const SparsePolynomial& p) {
  GiNaC::epvector terms;
  terms.reserve(p.size());
  GiNaC::ex constant = GiNaC::numeric(0);
  for (const SparseTerm& t : p.terms()) {
    const GiNaC::ex c = coefficient(t.coefficient);
    if (t.monomial.is_one()) {
      constant = c;
      continue;
    }
    auto [it, inserted] = products_.try_emplace(t.monomial);
    if (inserted) it->second = product(t.monomial);
    terms.emplace_back(it->second, c);
  }
  if (terms.empty()) return constant;
  return GiNaC::dynallocate<GiNaC::add>(std::move(terms), constant);
}

}  // namespace hisnet::symbolic
