#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "codegen/ir.h"

namespace hisnet::codegen {

/// Options of the lowering.
struct LowerOptions {
  /// Evaluate every output by the greedy Horner scheme of horner(output, inputs) (the output is
  /// expanded and split into monomials in the inputs first). Turn it on for expanded
  /// polynomials: it changes the evaluation scheme, so results differ from the expanded form in
  /// the last bits. Leave it off to evaluate exactly the structure that was passed in. The
  /// scheme is built directly in the IR, without GiNaC's normalisation of partial sums (which
  /// would pull a numeric content factor out of every level).
  bool horner = false;
};

/// Lowers GiNaC expressions into one straight-line Program.
///
/// The program reads `inputs[i]` from in[i] and writes `outputs[k]` to out[k]. Supported: sums,
/// products, integer powers (multiplication chains by repeated squaring; a negative exponent
/// costs one division), half-integer powers (via sqrt), exp, log, real numbers (rationals are
/// rounded correctly to double: exactly p/q when |p|, q <= 2^53, else via CLN) and GiNaC
/// constants such as Pi (evaluated with evalf). Anything else throws UnsupportedExpressionError
/// naming the node kind and the output it came from.
///
/// Determinism: the emitted program depends only on the mathematical structure of the
/// expressions and the names (and order) of the inputs, never on GiNaC's internal term order,
/// symbol serials or addresses. Operands of every sum and product are sorted by a structural key
/// built from symbol names (numeric coefficients sort last), and signs are canonicalised: GiNaC
/// stores a sum inside a product or power with a sign that depends on its term order
/// (x*(2*a - 3*b) or -x*(3*b - 2*a)); lower() pulls signs out of products and odd powers and
/// stores every sum with a positive leading summand, which is exact in IEEE arithmetic.
///
/// Common subexpressions: identical subtrees (also across outputs) are computed once; the
/// rewriting is value-preserving apart from the order of summands and factors (no
/// distribution, no factoring). Negative coefficients become Sub or Neg.
///
/// Example:
///
///     GiNaC::symbol x("x"), y("y");
///     Program p = lower({x, y}, {pow(x + y, 2), 3 * x - y});
///     // t0 = in[0] + in[1]; out[0] = t0 * t0; out[1] = in[0] * 3.0 - in[1];
Program lower(const std::vector<GiNaC::symbol>& inputs, const std::vector<GiNaC::ex>& outputs,
              const LowerOptions& options = {});

/// The exact Jacobian of `outputs` with respect to the inputs `columns` (indices into `inputs`):
/// GiNaC's diff(outputs[i], inputs[columns[j]]) lowered, as lower() does with `options`, into
/// one Program whose output i * columns.size() + j is that derivative (row-major). The inputs
/// are the same as lower(inputs, outputs)'s. Deterministic like lower(): GiNaC's term order of
/// the derivatives never reaches the program. Throws CodegenError for a column out of range.
Program lower_jacobian(const std::vector<GiNaC::symbol>& inputs,
                       const std::vector<GiNaC::ex>& outputs, const std::vector<int>& columns,
                       const LowerOptions& options = {});

/// Polynomials in `s` lowered to their coefficients. The coefficient of s^j of polynomial k is
/// output offsets[k] + j of `program`, for j = 0 .. degrees[k] (ascending powers).
struct PolynomialCoefficients {
  Program program;
  std::vector<int> degrees;
  std::vector<int> offsets;
};

/// Expands every polynomial in `s`, collects its coefficients of s^0 .. s^degree and lowers all
/// coefficients of all polynomials into one Program (sharing subexpressions across them). With
/// options.horner each coefficient is rewritten by horner(coefficient, inputs) first.
///
/// Pass numerators and denominators of rational functions separately (GiNaC numer_denom()).
/// Throws UnsupportedExpressionError if a polynomial has negative powers of `s` or a
/// coefficient still depends on `s` (e.g. exp(s)). `s` must not be among `inputs`.
PolynomialCoefficients lower_polynomial_coefficients(const std::vector<GiNaC::symbol>& inputs,
                                                     const std::vector<GiNaC::ex>& polynomials,
                                                     const GiNaC::symbol& s,
                                                     const LowerOptions& options = {});

}  // namespace hisnet::codegen
