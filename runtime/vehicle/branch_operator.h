#pragma once
/// \file
/// The branch operator of one HIS pipeline (docs/MODEL.md §3.4): the accumulator-branch pressure is
/// p_b = G(s) xi with xi = a^T Delta the volume pushed into the branch, G(s) = s Z_b(s)
/// = s Z_N(s) + 1/C_A, given as a ratio of real polynomials.

#include <complex>
#include <string_view>

#include <Eigen/Core>

#include "runtime/numerics/polynomial.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

/// G(s) = P(s)/Q(s), coefficients in ascending powers of s. deg P <= deg Q + 2 (an inertance
/// in series adds mass; a higher excess would be a differentiator of acceleration).
struct BranchOperator {
  Polynomial P;
  Polynomial Q;
};

/// Throws ModelError unless P and Q are non-empty, finite, Q's last (leading) coefficient is
/// nonzero and deg P <= deg Q + 2. label (e.g. "branch A") prefixes the message.
void validate_branch(const BranchOperator& g, std::string_view label);

/// Largest deg Q the state space realises (a branch adds at most deg Q states per pipeline).
inline constexpr int kMaxBranchOrder = 16;
/// Coefficient vectors of at most kMaxBranchOrder + 1 entries, on the stack (no allocation).
using BranchCoefficients = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBranchOrder + 1, 1>;

/// G(s) = g2 s^2 + g1 s + g0 + remainder(s)/denominator(s), deg remainder < deg denominator
/// (docs/MODEL.md §3.4 split: g2 -> mass, g1 -> damping, g0 -> stiffness, remainder -> states).
/// remainder has deg Q entries, denominator deg Q + 1 (= Q); ascending powers of s.
struct BranchSplit {
  double g0 = 0.0;
  double g1 = 0.0;
  double g2 = 0.0;
  BranchCoefficients remainder;
  BranchCoefficients denominator;
};
/// Allocation-free; throws ModelError as validate_branch, or when deg Q > kMaxBranchOrder.
BranchSplit split_branch(const BranchOperator& g, std::string_view label);

/// G(s) = P(s)/Q(s) evaluated directly.
std::complex<double> evaluate_branch(const BranchOperator& g, std::complex<double> s);

/// Benchmark branch G = R_a s + 1/C_A (docs/MODEL.md §3.4): P = {1/C_A, R_a}, Q = {1}.
BranchOperator benchmark_branch(const VehicleParameters& p);

/// G(s) = s Z_N(s) + 1/C_A for a network impedance Z_N = num/den (docs/MODEL.md §3.2, §7 table):
/// P = C_A s num + den, Q = C_A den.
BranchOperator branch_from_network_impedance(const Polynomial& num, const Polynomial& den,
                                             double C_A);

}  // namespace hisnet::runtime
