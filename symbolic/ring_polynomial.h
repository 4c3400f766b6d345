#pragma once
/// \file
/// Polynomials in s over a coefficient ring, and their determinants, written once and used with
/// several rings: GiNaC expressions and int64 sparse polynomials (symbolic/, the closed form;
/// sparse_ring.h) and straight-line program nodes (codegen/, the evaluators). Nothing here
/// expands coefficients: whether products of sums stay shared sub-expressions is the ring's
/// choice.
///
/// A Ring provides `using Value`, `Value zero()`, `Value one()`, `Value constant(int)`,
/// `Value add(Value, Value)`, `Value sub(Value, Value)`, `Value mul(Value, Value)`,
/// `Value neg(Value)` and `bool is_zero(const Value&)` (true only for a literal zero).

#include <functional>
#include <map>
#include <utility>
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

/// Minors of one square polynomial matrix (at most 32 × 32) by Laplace expansion along the first
/// remaining row, every minor memoised by its (row set, column set). One instance serves the
/// determinant and all cofactors, which share most of their minors (the cofactors of a 6 × 6
/// system reuse the determinant's minors below the deleted row), so each minor is computed, and
/// in an expanding ring expanded, once.
template <class Ring>
class RingMinors {
 public:
  using P = RingPolynomial<Ring>;
  RingMinors(Ring& r, const std::vector<std::vector<P>>& m) : r_(r), m_(m) {
    HISNET_DEMAND(m.size() <= 32);
    for (const auto& row : m) HISNET_DEMAND(row.size() == m.size());
  }
  /// Determinant of the sub-matrix on the rows and columns of the two bit masks (equal counts).
  P det(unsigned rows, unsigned cols) {
    HISNET_DEMAND(__builtin_popcount(rows) == __builtin_popcount(cols));
    if (rows == 0) return P(r_, {r_.one()});
    const auto key = std::make_pair(rows, cols);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    const int row = __builtin_ctz(rows);
    const unsigned rest = rows & (rows - 1);
    P acc;
    int position = 0;  // the sign alternates with the column's position among those left
    for (int j = 0; j < static_cast<int>(m_.size()); ++j) {
      if (!(cols & (1u << j))) continue;
      const P& entry = m_[static_cast<size_t>(row)][static_cast<size_t>(j)];
      if (!entry.is_zero()) {
        const P term = P::mul(r_, entry, det(rest, cols & ~(1u << j)));
        acc = (position % 2 == 0) ? P::add(r_, acc, term) : P::sub(r_, acc, term);
      }
      ++position;
    }
    memo_.emplace(key, acc);
    return acc;
  }
  /// det(M) with row skip_row and column skip_col removed (-1: none): the minor of a cofactor.
  P minor(int skip_row = -1, int skip_col = -1) {
    const unsigned all = m_.size() == 32 ? ~0u : (1u << m_.size()) - 1;
    const unsigned rows = skip_row < 0 ? all : all & ~(1u << skip_row);
    const unsigned cols = skip_col < 0 ? all : all & ~(1u << skip_col);
    return det(rows, cols);
  }

 private:
  Ring& r_;
  const std::vector<std::vector<P>>& m_;
  std::map<std::pair<unsigned, unsigned>, P> memo_;
};

/// det(M) of a square polynomial matrix by Laplace expansion along the rows, every minor
/// memoised (O(n 2^n) polynomial products). `skip_row`/`skip_col` drop one row and column: the
/// minors for cofactors. For several minors of one matrix, share a RingMinors instead.
template <class Ring>
RingPolynomial<Ring> ring_determinant(Ring& r,
                                      const std::vector<std::vector<RingPolynomial<Ring>>>& m,
                                      int skip_row = -1, int skip_col = -1) {
  RingMinors<Ring> minors(r, m);
  return minors.minor(skip_row, skip_col);
}

}  // namespace hisnet::symbolic
