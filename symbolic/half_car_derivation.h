#pragma once
/// \file
/// The half-car derivation (docs/MODEL.md §2–§3) written once over a coefficient ring, so that the
/// closed form (GiNaC, symbolic/half_car.cpp) and the generated evaluator (program nodes,
/// codegen/models) come from the same sequence of operations. See half_car.h for the equations.
///
/// Why a ring and not GiNaC alone: GiNaC's automatic evaluation reshapes sums and products in an
/// order that depends on symbol serials and hash values, so two runs can give expressions that
/// are equal but structurally different, and generated code would not be byte-identical.
/// Building the program from our own operation sequence makes the output deterministic; the
/// equivalence tests check it against GiNaC's closed form.

#include <string>
#include <vector>

#include "symbolic/ring_polynomial.h"

namespace hisnet::symbolic {

template <class Ring>
struct RingBranch {
  RingPolynomial<Ring> P, Q;  ///< G(s) = P(s)/Q(s)
};

template <class Ring>
struct RingHalfCar {
  RingPolynomial<Ring> den;                            ///< det S(s)
  std::vector<std::vector<RingPolynomial<Ring>>> num;  ///< [output][input]
};

/// Ring must also provide `Value symbol(const std::string& name)` for the host parameters
/// m_s, I_r, m_uL, m_uR, l_L, l_R, k_L, k_R, k_tL, k_tR, c_tL, c_tR, A_u, A_l, R_u, R_l.
template <class Ring>
RingHalfCar<Ring> derive_half_car_in(Ring& r, const RingBranch<Ring>& ba,
                                     const RingBranch<Ring>& bb) {
  using P = RingPolynomial<Ring>;
  using V = typename Ring::Value;
  auto poly = [&](std::vector<V> c) { return P(r, std::move(c)); };
  auto constant = [&](const V& v) { return P(r, {v}); };
  const V ms = r.symbol("m_s"), Ir = r.symbol("I_r"), muL = r.symbol("m_uL"),
          muR = r.symbol("m_uR"), lL = r.symbol("l_L"), lR = r.symbol("l_R"), kL = r.symbol("k_L"),
          kR = r.symbol("k_R"), ktL = r.symbol("k_tL"), ktR = r.symbol("k_tR"),
          ctL = r.symbol("c_tL"), ctR = r.symbol("c_tR"), Au = r.symbol("A_u"),
          Al = r.symbol("A_l"), Ru = r.symbol("R_u"), Rl = r.symbol("R_l");
  const V zero = r.zero(), one = r.one(), minus_one = r.constant(-1);
  // T (2×4): Δ = T q (docs/MODEL.md §1).
  const V T[2][4] = {{minus_one, r.neg(lL), one, zero}, {minus_one, lR, zero, one}};
  // a_A = [−A_u, A_l], a_B = [A_l, −A_u] (docs/MODEL.md §3.4).
  const V aA[2] = {r.neg(Au), Al}, aB[2] = {Al, r.neg(Au)};
  // Valve damping per station: C_v = A_u² R_u + A_l² R_l.
  const V cv = r.add(r.mul(r.mul(Au, Au), Ru), r.mul(r.mul(Al, Al), Rl));
  const P strut[2] = {poly({kL, cv}), poly({kR, cv})};  // K_s + s C_v
  const P mass[4] = {poly({zero, zero, ms}), poly({zero, zero, Ir}), poly({zero, zero, muL}),
                     poly({zero, zero, muR})};
  const P tyre[4] = {P(), P(), poly({ktL, ctL}), poly({ktR, ctR})};

  std::vector<std::vector<P>> S(6, std::vector<P>(6));
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) {
      P e;
      for (int st = 0; st < 2; ++st) {
        if (r.is_zero(T[st][i]) || r.is_zero(T[st][j])) continue;
        e = P::add(r, e, P::scale(r, strut[st], r.mul(T[st][i], T[st][j])));
      }
      if (i == j) e = P::add(r, P::add(r, e, mass[i]), tyre[i]);
      S[i][j] = e;
    }
    V ta = zero, tb = zero;  // (Tᵀ a_X)_i
    for (int st = 0; st < 2; ++st) {
      if (r.is_zero(T[st][i])) continue;
      ta = r.add(ta, r.mul(T[st][i], aA[st]));
      tb = r.add(tb, r.mul(T[st][i], aB[st]));
    }
    S[i][4] = constant(ta);
    S[i][5] = constant(tb);
  }
  // Branch rows: Q_X p_X − P_X a_Xᵀ T q = 0.
  const RingBranch<Ring>* branches[2] = {&ba, &bb};
  const V* avec[2] = {aA, aB};
  for (size_t x = 0; x < 2; ++x) {
    const size_t row = 4 + x;
    for (size_t j = 0; j < 4; ++j) {
      V at = zero;
      for (int st = 0; st < 2; ++st) {
        if (!r.is_zero(T[st][j])) at = r.add(at, r.mul(avec[x][st], T[st][j]));
      }
      S[row][j] = r.is_zero(at) ? P() : P::negate(r, P::scale(r, branches[x]->P, at));
    }
    S[row][row] = branches[x]->Q;
  }

  RingHalfCar<Ring> out;
  RingMinors<Ring> minors(r, S);  // shared by the determinant and every cofactor
  out.den = minors.minor();
  // Inputs enter rows: z_rL → row 2 (k_tL + c_tL s), z_rR → row 3, M_x → row 1 (docs/MODEL.md §2).
  const int input_row[3] = {2, 3, 1};
  const P input_poly[3] = {tyre[2], tyre[3], constant(one)};
  // Cramer: x_j = Σ_i b_i C_ij / det S, cofactor C_ij = (−1)^{i+j} M_ij.
  std::vector<std::vector<P>> xnum(6, std::vector<P>(3));
  for (int j = 0; j < 6; ++j) {
    for (int u = 0; u < 3; ++u) {
      const int i = input_row[u];
      P cof = minors.minor(i, j);
      if ((i + j) % 2) cof = P::negate(r, cof);
      xnum[static_cast<size_t>(j)][static_cast<size_t>(u)] = P::mul(r, input_poly[u], cof);
    }
  }
  auto delta = [&](int st, size_t u) {
    P acc;
    for (size_t j = 0; j < 4; ++j) {
      if (!r.is_zero(T[st][j])) acc = P::add(r, acc, P::scale(r, xnum[j][u], T[st][j]));
    }
    return acc;
  };
  out.num.assign(9, std::vector<P>(3));
  for (size_t u = 0; u < 3; ++u) {
    out.num[0][u] = xnum[0][u];                  // z_s
    out.num[1][u] = xnum[1][u];                  // theta
    out.num[2][u] = P::shift(r, xnum[0][u], 2);  // zdd_s = s² z_s
    out.num[3][u] = delta(0, u);                 // Delta_L
    out.num[4][u] = delta(1, u);                 // Delta_R
    for (int st = 0; st < 2; ++st) {             // F = (k + s C_v) Δ + a_A p_A + a_B p_B
      P f = P::mul(r, strut[st], delta(st, u));
      f = P::add(r, f, P::scale(r, xnum[4][u], aA[st]));
      f = P::add(r, f, P::scale(r, xnum[5][u], aB[st]));
      out.num[5 + static_cast<size_t>(st)][u] = f;
    }
    for (size_t w = 0; w < 2; ++w) {  // F_t = (k_t + c_t s)(z_r − z_u)
      const P zr = (u == w) ? out.den : P();
      out.num[7 + w][u] = P::mul(r, tyre[2 + w], P::sub(r, zr, xnum[2 + w][u]));
    }
  }
  return out;
}

}  // namespace hisnet::symbolic
