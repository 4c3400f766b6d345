#pragma once
/// \file
/// Polynomials in s over a coefficient ring, and their determinants, written once and used with
/// two rings: GiNaC expressions (symbolic/, the closed form) and straight-line program nodes
/// (codegen/, the evaluators). Coefficients are never expanded: products of sums stay shared
/// sub-expressions.
///
/// A Ring provides `using Value`, `Value zero()`, `Value one()`, `Value constant(int)`,
/// `Value add(Value, Value)`, `Value sub(Value, Value)`, `Value mul(Value, Value)`,
/// `Value neg(Value)` and `bool is_zero(const Value&)` (true only for a literal zero).

#include <functional>
#include <map>
#include <vector>

#include "network/errors.h"

namespace hisnet::symbolic {

template <class Ring>
class RingPolynomial {
 public:
  using Value = typename Ring::Value;

  RingPolynomial() = default;
  /// Coefficients in ascending powers of s.
  RingPolynomial(Ring& ring, std::vector<Value> c) : c_(std::move(c)) { trim(ring); }

  const std::vector<Value>& coefficients() const { return c_; }
  int degree() const { return static_cast<int>(c_.size()) - 1; }
  bool is_zero() const { return c_.empty(); }

  static RingPolynomial add(Ring& r, const RingPolynomial& a, const RingPolynomial& b) {
    std::vector<Value> c(std::max(a.c_.size(), b.c_.size()), r.zero());
    for (size_t k = 0; k < c.size(); ++k) {
      const bool ha = k < a.c_.size(), hb = k < b.c_.size();
      if (ha && hb) {
        c[k] = r.add(a.c_[k], b.c_[k]);
      } else {
        c[k] = ha ? a.c_[k] : b.c_[k];
      }
    }
    return RingPolynomial(r, std::move(c));
  }
  static RingPolynomial sub(Ring& r, const RingPolynomial& a, const RingPolynomial& b) {
    std::vector<Value> c(std::max(a.c_.size(), b.c_.size()), r.zero());
    for (size_t k = 0; k < c.size(); ++k) {
      const bool ha = k < a.c_.size(), hb = k < b.c_.size();
      if (ha && hb) {
        c[k] = r.sub(a.c_[k], b.c_[k]);
      } else {
        c[k] = ha ? a.c_[k] : r.neg(b.c_[k]);
      }
    }
    return RingPolynomial(r, std::move(c));
  }
  static RingPolynomial mul(Ring& r, const RingPolynomial& a, const RingPolynomial& b) {
    if (a.is_zero() || b.is_zero()) return {};
    std::vector<Value> c(a.c_.size() + b.c_.size() - 1, r.zero());
    for (size_t i = 0; i < a.c_.size(); ++i) {
      if (r.is_zero(a.c_[i])) continue;
      for (size_t j = 0; j < b.c_.size(); ++j) {
        if (r.is_zero(b.c_[j])) continue;
        c[i + j] = r.add(c[i + j], r.mul(a.c_[i], b.c_[j]));
      }
    }
    return RingPolynomial(r, std::move(c));
  }
  static RingPolynomial scale(Ring& r, const RingPolynomial& a, const Value& f) {
    if (r.is_zero(f)) return {};
    std::vector<Value> c;
    for (const auto& x : a.c_) c.push_back(r.mul(x, f));
    return RingPolynomial(r, std::move(c));
  }
  static RingPolynomial negate(Ring& r, const RingPolynomial& a) {
    std::vector<Value> c;
    for (const auto& x : a.c_) c.push_back(r.neg(x));
    return RingPolynomial(r, std::move(c));
  }
  /// Multiplication by s^k.
  static RingPolynomial shift(Ring& r, const RingPolynomial& a, int k) {
    if (a.is_zero()) return {};
    std::vector<Value> c(static_cast<size_t>(k), r.zero());
    c.insert(c.end(), a.c_.begin(), a.c_.end());
    return RingPolynomial(r, std::move(c));
  }

 private:
  void trim(Ring& r) {
    while (!c_.empty() && r.is_zero(c_.back())) c_.pop_back();
  }
  std::vector<Value> c_;
};

/// det(M) of a square polynomial matrix by Laplace expansion along the rows, every minor
/// memoised (O(n 2^n) polynomial products). `skip_row`/`skip_col` drop one row and column: the
/// minors for cofactors.
template <class Ring>
RingPolynomial<Ring> ring_determinant(Ring& r,
                                      const std::vector<std::vector<RingPolynomial<Ring>>>& m,
                                      int skip_row = -1, int skip_col = -1) {
  using P = RingPolynomial<Ring>;
  const int n = static_cast<int>(m.size());
  std::vector<int> rows, cols;
  for (int i = 0; i < n; ++i) {
    if (i != skip_row) rows.push_back(i);
    if (i != skip_col) cols.push_back(i);
  }
  HISNET_DEMAND(rows.size() == cols.size());
  const int k = static_cast<int>(rows.size());
  if (k == 0) return P(r, {r.one()});
  std::map<unsigned, P> memo;
  std::function<P(unsigned)> minor = [&](unsigned mask) -> P {
    const int size = __builtin_popcount(mask);
    if (size == 0) return P(r, {r.one()});
    auto it = memo.find(mask);
    if (it != memo.end()) return it->second;
    const int row = rows[static_cast<size_t>(k - size)];
    P acc;
    int position = 0;  // the sign alternates with the column's position among those left
    for (int j = 0; j < k; ++j) {
      if (!(mask & (1u << j))) continue;
      const P& entry =
          m[static_cast<size_t>(row)][static_cast<size_t>(cols[static_cast<size_t>(j)])];
      if (!entry.is_zero()) {
        const P term = P::mul(r, entry, minor(mask & ~(1u << j)));
        acc = (position % 2 == 0) ? P::add(r, acc, term) : P::sub(r, acc, term);
      }
      ++position;
    }
    memo.emplace(mask, acc);
    return acc;
  };
  return minor((1u << k) - 1);
}

}  // namespace hisnet::symbolic
