#pragma once
/// \file
/// The 4-DOF roll-plane half-car with the two-pipeline anti-roll HIS (docs/MODEL.md §2, §3), in
/// closed form.
///
/// Unknowns x = [z_s, θ, z_uL, z_uR, p_A, p_B]: the generalised coordinates q and the two
/// accumulator-branch pressures. The HIS enters through each pipeline's branch operator
/// G_X(s) = P_X(s)/Q_X(s) = s Z_bX(s) (docs/MODEL.md §3.4), so every entry of the system matrix is a
/// polynomial in s (fraction-free):
///
///   [M s² + Tᵀ(K_s + s C_v)T + K_t(s)] q + Tᵀ a_A p_A + Tᵀ a_B p_B = B_r(s) z_r + e_θ M_x
///   Q_X(s) p_X − P_X(s) a_Xᵀ T q = 0                                   (X = A, B)
///
/// with a_A = [−A_u, A_l], a_B = [A_l, −A_u], C_v = diag(A_u² R_u + A_l² R_l) (valves at the
/// chamber ports). The strut force is F = K_s Δ + s C_v Δ + a_A p_A + a_B p_B (spring plus HIS),
/// positive pushing the body up; Δ = T q is compression. Transfer functions follow by Cramer's
/// rule: one shared denominator det(S(s)) and a numerator per (output, input) pair.

#include <string>
#include <vector>

#include "symbolic/polynomial_in_s.h"
#include "symbolic/rational_function.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

/// Names of the model's inputs and outputs (docs/MODEL.md §2; JSON and command line spellings).
const std::vector<std::string>& half_car_inputs();  // z_rL z_rR M_x
const std::vector<std::string>&
half_car_outputs();  // z_s theta zdd_s Delta_L Delta_R F_L F_R F_tL F_tR
/// Host parameters the transfer functions depend on (the cylinder areas A_u, A_l replace the
/// bore and rod diameters; the runtime computes them).
const std::vector<std::string>& half_car_host_parameters();

/// A branch operator G(s) = P(s)/Q(s).
struct BranchOperator {
  PolynomialInS P, Q;
};

/// The benchmark branch R_a + 1/(C_A s): G = (C_A R_a s + 1)/C_A.
BranchOperator benchmark_branch(SymbolTable& symbols);
/// A candidate network Z_N in series with the accumulator: G = s Z_N + 1/C_A, reduced to
/// lowest terms (one normal()).
BranchOperator candidate_branch(const RationalFunction& z_network, SymbolTable& symbols);
/// A branch with symbolic coefficients <prefix>P0..P<deg_p>, <prefix>Q0..Q<deg_q>: the host
/// model is generated once as a function of them and reused by every candidate.
BranchOperator generic_branch(SymbolTable& symbols, const std::string& prefix, int deg_p,
                              int deg_q);

struct HalfCarTransferFunctions {
  PolynomialInS den;                            ///< det of the system matrix
  std::vector<std::vector<PolynomialInS>> num;  ///< [output][input]
};

/// How coefficients are kept: Shared leaves products of sums unexpanded (a DAG of shared minors:
/// fast, compact, what the code generator lowers); Expanded multiplies out every product as the
/// determinant expansion proceeds, so each shared minor is expanded once (the printed closed
/// form: every coefficient a sum of monomials).
///
/// Expanded computes in exact sparse polynomials with int64 coefficients (SparseRing,
/// sparse_ring.h), many times faster than expanding GiNaC expressions, and converts the results
/// to GiNaC. When a branch coefficient is not an integer polynomial in the table's symbols (e.g.
/// a rational 1/2), or an int64 coefficient or an exponent would overflow, it redoes the
/// derivation with GiNaC's expand() (arbitrary precision): the result is the same polynomial
/// either way, never a wrapped-around one.
enum class CoefficientForm { Shared, Expanded };

/// Derives the transfer-function matrix for the given branch operators of pipelines A and B.
HalfCarTransferFunctions derive_half_car(SymbolTable& symbols, const BranchOperator& a,
                                         const BranchOperator& b,
                                         CoefficientForm form = CoefficientForm::Shared);

}  // namespace hisnet::symbolic
