#include "symbolic/sparse_polynomial.h"

#include <algorithm>
#include <string>
#include <utility>

namespace hisnet::symbolic {

namespace {

constexpr std::uint64_t kGuardBits = 0x8080808080808080ull;

int shift_of(int index) { return 8 * (7 - index % 8); }

std::int64_t checked_add(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_add_overflow(a, b, &r)) {
    throw SparseOverflowError("sparse polynomial: coefficient sum overflows int64 (" +
                              std::to_string(a) + " + " + std::to_string(b) + ")");
  }
  return r;
}

std::int64_t checked_sub(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_sub_overflow(a, b, &r)) {
    throw SparseOverflowError("sparse polynomial: coefficient difference overflows int64 (" +
                              std::to_string(a) + " - " + std::to_string(b) + ")");
  }
  return r;
}

std::int64_t checked_mul(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_mul_overflow(a, b, &r)) {
    throw SparseOverflowError("sparse polynomial: coefficient product overflows int64 (" +
                              std::to_string(a) + " * " + std::to_string(b) + ")");
  }
  return r;
}

// Appends a term to a list ascending by monomial: combines it with the last term when the
// monomials agree, and drops the last term first when it cancelled to zero.
void append(std::vector<SparseTerm>& out, const SparseMonomial& m, std::int64_t c) {
  if (!out.empty()) {
    if (out.back().monomial == m) {
      out.back().coefficient = checked_add(out.back().coefficient, c);
      return;
    }
    if (out.back().coefficient == 0) out.pop_back();
  }
  out.push_back({m, c});
}

void drop_trailing_zero(std::vector<SparseTerm>& out) {
  if (!out.empty() && out.back().coefficient == 0) out.pop_back();
}

// a ± b by merging the sorted term lists.
template <bool kSubtract>
std::vector<SparseTerm> merge(const std::vector<SparseTerm>& a, const std::vector<SparseTerm>& b) {
  std::vector<SparseTerm> out;
  out.reserve(a.size() + b.size());
  size_t i = 0, j = 0;
  auto from_b = [&](std::int64_t c) { return kSubtract ? checked_sub(0, c) : c; };
  while (i < a.size() && j < b.size()) {
    if (a[i].monomial < b[j].monomial) {
      out.push_back(a[i++]);
    } else if (b[j].monomial < a[i].monomial) {
      out.push_back({b[j].monomial, from_b(b[j].coefficient)});
      ++j;
    } else {
      const std::int64_t c = kSubtract ? checked_sub(a[i].coefficient, b[j].coefficient)
                                       : checked_add(a[i].coefficient, b[j].coefficient);
      if (c != 0) out.push_back({a[i].monomial, c});
      ++i;
      ++j;
    }
  }
  for (; i < a.size(); ++i) out.push_back(a[i]);
  for (; j < b.size(); ++j) out.push_back({b[j].monomial, from_b(b[j].coefficient)});
  return out;
}

}  // namespace

SparseMonomial SparseMonomial::variable(int index, int exponent) {
  HISNET_DEMAND(index >= 0 && index < kMaxVariables);
  HISNET_DEMAND(exponent >= 0);
  if (exponent > kMaxExponent) {
    throw SparseOverflowError("sparse polynomial: exponent " + std::to_string(exponent) +
                              " exceeds " + std::to_string(kMaxExponent));
  }
  SparseMonomial m;
  m.w_[static_cast<size_t>(index / 8)] = static_cast<std::uint64_t>(exponent) << shift_of(index);
  return m;
}

int SparseMonomial::exponent(int index) const {
  HISNET_DEMAND(index >= 0 && index < kMaxVariables);
  return static_cast<int>((w_[static_cast<size_t>(index / 8)] >> shift_of(index)) & 0x7f);
}

int SparseMonomial::total_degree() const {
  int d = 0;
  for (std::uint64_t w : w_) {
    for (; w != 0; w >>= 8) d += static_cast<int>(w & 0x7f);
  }
  return d;
}

size_t SparseMonomial::hash() const {
  std::uint64_t h = 0;
  for (std::uint64_t w : w_) h = (h ^ w) * 0x9e3779b97f4a7c15ull;  // multiplicative mixing
  return static_cast<size_t>(h ^ (h >> 29));
}

SparseMonomial operator*(const SparseMonomial& a, const SparseMonomial& b) {
  // Exponents are below 128, so byte sums stay below 256 and never carry into the next byte;
  // a set guard bit means an exponent reached 128.
  SparseMonomial m;
  std::uint64_t guard = 0;
  for (size_t k = 0; k < 4; ++k) {
    m.w_[k] = a.w_[k] + b.w_[k];
    guard |= m.w_[k];
  }
  if (guard & kGuardBits) {
    throw SparseOverflowError("sparse polynomial: an exponent exceeds " +
                              std::to_string(SparseMonomial::kMaxExponent));
  }
  return m;
}

SparsePolynomial::SparsePolynomial(std::vector<SparseTerm>&& terms) {
  if (!terms.empty()) t_ = std::make_shared<const std::vector<SparseTerm>>(std::move(terms));
}

SparsePolynomial SparsePolynomial::constant(std::int64_t c) {
  return monomial(SparseMonomial(), c);
}

SparsePolynomial SparsePolynomial::variable(int index) {
  return monomial(SparseMonomial::variable(index), 1);
}

SparsePolynomial SparsePolynomial::monomial(const SparseMonomial& m, std::int64_t c) {
  if (c == 0) return {};
  return SparsePolynomial(std::vector<SparseTerm>{{m, c}});
}

SparsePolynomial SparsePolynomial::from_terms(std::vector<SparseTerm> terms) {
  std::stable_sort(terms.begin(), terms.end(), [](const SparseTerm& x, const SparseTerm& y) {
    return x.monomial < y.monomial;
  });
  std::vector<SparseTerm> out;
  out.reserve(terms.size());
  for (const SparseTerm& t : terms) append(out, t.monomial, t.coefficient);
  drop_trailing_zero(out);
  return SparsePolynomial(std::move(out));
}

const std::vector<SparseTerm>& SparsePolynomial::terms() const {
  static const std::vector<SparseTerm> none;
  return t_ ? *t_ : none;
}

SparsePolynomial operator+(const SparsePolynomial& a, const SparsePolynomial& b) {
  if (a.is_zero()) return b;
  if (b.is_zero()) return a;
  return SparsePolynomial(merge<false>(a.terms(), b.terms()));
}

SparsePolynomial operator-(const SparsePolynomial& a, const SparsePolynomial& b) {
  if (b.is_zero()) return a;
  return SparsePolynomial(merge<true>(a.terms(), b.terms()));
}

SparsePolynomial operator-(const SparsePolynomial& a) {
  std::vector<SparseTerm> out;
  out.reserve(a.size());
  for (const SparseTerm& t : a.terms()) out.push_back({t.monomial, checked_sub(0, t.coefficient)});
  return SparsePolynomial(std::move(out));
}

// Johnson's heap method: with x the shorter factor, the products x_i y_0, x_i y_1, … form one
// ascending stream per term of x (the order is compatible with multiplication); a min-heap of
// the streams' heads yields the product's terms in ascending order, so like terms arrive
// together and combine on the fly, without a hash table or a final sort.
SparsePolynomial operator*(const SparsePolynomial& a, const SparsePolynomial& b) {
  if (a.is_zero() || b.is_zero()) return {};
  const std::vector<SparseTerm>& x = a.size() <= b.size() ? a.terms() : b.terms();
  const std::vector<SparseTerm>& y = a.size() <= b.size() ? b.terms() : a.terms();
  std::vector<SparseTerm> out;
  if (x.size() == 1) {  // a monomial times a polynomial keeps the order, and nothing cancels
    out.reserve(y.size());
    for (const SparseTerm& t : y) {
      out.push_back({x[0].monomial * t.monomial, checked_mul(x[0].coefficient, t.coefficient)});
    }
    return SparsePolynomial(std::move(out));
  }
  struct Head {
    SparseMonomial m;
    std::uint32_t i, j;  // stream x_i, at y_j
  };
  // p's head comes after q's: as the "less" of a std heap, it puts the earliest head on top.
  const auto later = [](const Head& p, const Head& q) {
    return q.m < p.m || (q.m == p.m && q.i < p.i);
  };
  std::vector<Head> heap;
  heap.reserve(x.size());
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    heap.push_back({x[i].monomial * y[0].monomial, i, 0});
  }
  std::make_heap(heap.begin(), heap.end(), later);
  out.reserve(y.size() + x.size());
  size_t live = heap.size();
  while (live > 0) {
    Head h = heap[0];
    append(out, h.m, checked_mul(x[h.i].coefficient, y[h.j].coefficient));
    // Advance the stream at the top, or retire it, then sift the new top down.
    if (++h.j < y.size()) {
      h.m = x[h.i].monomial * y[h.j].monomial;
    } else {
      h = heap[--live];
    }
    size_t k = 0;
    for (;;) {
      size_t c = 2 * k + 1;
      if (c >= live) break;
      if (c + 1 < live && later(heap[c], heap[c + 1])) ++c;
      if (!later(h, heap[c])) break;
      heap[k] = heap[c];
      k = c;
    }
    if (live > 0) heap[k] = h;
  }
  drop_trailing_zero(out);
  return SparsePolynomial(std::move(out));
}

bool operator==(const SparsePolynomial& a, const SparsePolynomial& b) {
  if (a.size() != b.size()) return false;
  const auto& x = a.terms();
  const auto& y = b.terms();
  for (size_t k = 0; k < x.size(); ++k) {
    if (!(x[k].monomial == y[k].monomial) || x[k].coefficient != y[k].coefficient) return false;
  }
  return true;
}

}  // namespace hisnet::symbolic
