#pragma once
/// \file
/// Sparse multivariate polynomials with int64 coefficients in at most 32 variables (indices
/// 0..31; names live in SparseRing, sparse_ring.h): the fast exact arithmetic behind the fully
/// expanded half-car closed form (CoefficientForm::Expanded, half_car.h).
///
/// A monomial is a packed exponent vector, one byte per variable, 7 bits of exponent (at most
/// 127) and a guard bit, so a product of monomials is four word additions and a test of the
/// guard bits. Terms are kept sorted by monomial in ascending lexicographic order of the exponent
/// vector (variable 0 most significant), like-terms combined and zero coefficients dropped: every
/// polynomial has exactly one representation, and the term order depends only on the variable
/// indices, never on addresses or hashes.
///
/// Every coefficient or exponent that would leave its range throws SparseOverflowError; nothing
/// wraps around silently.
///
/// Values are immutable and share their terms (copying is a reference-count increment), so the
/// memoised minors of ring_polynomial.h are as cheap to copy as GiNaC expressions.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "network/errors.h"

namespace hisnet::symbolic {

/// An int64 coefficient or a 7-bit exponent of a SparsePolynomial left its range. Callers that
/// can redo the computation in GiNaC (arbitrary precision) catch it and do so.
class SparseOverflowError : public InternalError {
 public:
  using InternalError::InternalError;
};

/// A monomial x_0^e_0 ⋯ x_31^e_31, 0 ≤ e_i ≤ 127.
class SparseMonomial {
 public:
  static constexpr int kMaxVariables = 32;
  static constexpr int kMaxExponent = 127;

  /// The monomial 1.
  SparseMonomial() = default;
  /// x_index^exponent; throws SparseOverflowError for an exponent above kMaxExponent and
  /// hisnet::InternalError for an index outside [0, kMaxVariables).
  static SparseMonomial variable(int index, int exponent = 1);

  int exponent(int index) const;
  bool is_one() const { return w_[0] == 0 && w_[1] == 0 && w_[2] == 0 && w_[3] == 0; }
  /// Sum of the exponents.
  int total_degree() const;
  /// A hash of the exponent vector (for hash maps keyed by monomial).
  size_t hash() const;

  /// The product; throws SparseOverflowError when an exponent would exceed kMaxExponent.
  friend SparseMonomial operator*(const SparseMonomial& a, const SparseMonomial& b);
  friend bool operator==(const SparseMonomial& a, const SparseMonomial& b) { return a.w_ == b.w_; }
  /// Lexicographic order of the exponent vectors (compatible with multiplication).
  friend bool operator<(const SparseMonomial& a, const SparseMonomial& b) { return a.w_ < b.w_; }

 private:
  // Variable i is byte 7 - i % 8 of word i / 8, so comparing the words as unsigned integers
  // compares the exponent vectors lexicographically.
  std::array<std::uint64_t, 4> w_{};
};

struct SparseMonomialHash {
  size_t operator()(const SparseMonomial& m) const { return m.hash(); }
};

struct SparseTerm {
  SparseMonomial monomial;
  std::int64_t coefficient;
};

class SparsePolynomial {
 public:
  /// The zero polynomial.
  SparsePolynomial() = default;
  static SparsePolynomial constant(std::int64_t c);
  /// x_index.
  static SparsePolynomial variable(int index);
  static SparsePolynomial monomial(const SparseMonomial& m, std::int64_t c);
  /// Any list of terms, in any order: sorted, like terms combined, zeros dropped.
  static SparsePolynomial from_terms(std::vector<SparseTerm> terms);

  /// True only for the zero polynomial (no terms).
  bool is_zero() const { return !t_; }
  size_t size() const { return t_ ? t_->size() : 0; }
  /// Ascending by monomial; empty for zero.
  const std::vector<SparseTerm>& terms() const;

  friend SparsePolynomial operator+(const SparsePolynomial& a, const SparsePolynomial& b);
  friend SparsePolynomial operator-(const SparsePolynomial& a, const SparsePolynomial& b);
  friend SparsePolynomial operator-(const SparsePolynomial& a);
  friend SparsePolynomial operator*(const SparsePolynomial& a, const SparsePolynomial& b);
  /// Same terms (the representation is canonical, so this is equality of polynomials).
  friend bool operator==(const SparsePolynomial& a, const SparsePolynomial& b);

 private:
  explicit SparsePolynomial(std::vector<SparseTerm>&& terms);
  std::shared_ptr<const std::vector<SparseTerm>> t_;  // null for zero, never empty
};

}  // namespace hisnet::symbolic
