#pragma once
/// \file
/// The mechanical part of the half-car state space (docs/MODEL.md §2, §3.4) in closed form, written
/// once over a field so that the GiNaC closed form (symbolic/half_car_state_space.cpp) and the
/// generated evaluator (codegen/models, generated/half_car_state_space.cpp) come from the same
/// operation sequence (see half_car_derivation.h for why a ring and not GiNaC alone).
///
/// Each pipeline's branch operator is split as G_X = g2 s² + g1 s + g0 + G_sp(s) (docs/MODEL.md
/// §3.4): g2 a aᵀ enters the mass matrix (an inertance is an inerter on the volume ξ_X),
/// g1 a aᵀ the damping, g0 a aᵀ the stiffness. The strictly proper remainder G_sp is realised
/// numerically by the runtime (p_sp,X = c_X η_X, η_X' = A_X η_X + b_X ξ_X); this derivation
/// gives how p_sp,X couples back: `coupling` into the velocity equations and `output` into the
/// outputs. The remainder's realisation is the only part that is not one closed form across
/// parameter values (its size drops when factors cancel).
///
/// States x = [q, v], q = [z_s, θ, z_uL, z_uR], v = q' − E u with E = M⁻¹ C_r, which keeps u'
/// out of the state equation (tyre damping acts on z_r'); outputs y = C x + D u + D1 u' +
/// Σ_X output_X p_sp,X in the order z_s, θ, z̈_s, Δ_L, Δ_R, F_L, F_R, F_tL, F_tR.
///
/// The mass matrix M = M0 + Σ_X g2_X u_X u_Xᵀ (M0 = diag(m_s, I_r, m_uL, m_uR), u_X = Tᵀ a_X) is
/// inverted by the Woodbury identity M⁻¹ = M0⁻¹ − Y (I + G2 W)⁻¹ G2 Yᵀ with Y = M0⁻¹ U,
/// W = Uᵀ Y, G2 = diag(g2_A, g2_B): one 2×2 inverse instead of a 4×4 one, exact for any g2.

#include <array>
#include <string>

namespace hisnet::symbolic {

/// Field: a ring (ring_polynomial.h) plus `Value div(Value, Value)`.
template <class Field>
struct RingMechanicalStateSpace {
  using V = typename Field::Value;
  std::array<std::array<V, 8>, 8> A;  ///< x' = A x + B u (+ coupling terms)
  std::array<std::array<V, 3>, 8> B;
  std::array<std::array<V, 8>, 9> C;  ///< y = C x + D u + D1 u' (+ output terms)
  std::array<std::array<V, 3>, 9> D;
  std::array<std::array<V, 3>, 9> D1;
  std::array<std::array<V, 4>, 2> xi;        ///< ξ_X = Σ_i xi[X][i] q_i (branch volume)
  std::array<std::array<V, 4>, 2> coupling;  ///< v_i' gains coupling[X][i] p_sp,X
  std::array<std::array<V, 9>, 2> output;    ///< y_o gains output[X][o] p_sp,X
};

/// Host parameters as in half_car_derivation.h (m_s ... R_l, areas A_u and A_l); g[X] =
/// {g0, g1, g2} of pipeline X = A (0), B (1).
template <class Field>
RingMechanicalStateSpace<Field> derive_mechanical_state_space_in(
    Field& f, const std::array<std::array<typename Field::Value, 3>, 2>& g) {
  using V = typename Field::Value;
  // An affine quantity: coefficients on x (8), u (3), u' (3) and p_sp (2).
  constexpr int kX = 0, kU = 8, kUd = 11, kP = 14, kN = 16;
  using Row = std::array<V, kN>;
  const V zero = f.zero(), one = f.one();
  auto row = [&] {
    Row r;
    r.fill(zero);
    return r;
  };
  auto axpy = [&](Row& acc, const V& w, const Row& r) {  // acc += w r
    if (f.is_zero(w)) return;
    for (int k = 0; k < kN; ++k) {
      if (!f.is_zero(r[k])) acc[k] = f.add(acc[k], f.mul(w, r[k]));
    }
  };
  auto combination = [&](const std::array<V, 4>& w, const std::array<Row, 4>& r) {
    Row acc = row();
    for (int i = 0; i < 4; ++i) axpy(acc, w[i], r[i]);
    return acc;
  };

  const V ms = f.symbol("m_s"), Ir = f.symbol("I_r"), muL = f.symbol("m_uL"),
          muR = f.symbol("m_uR"), lL = f.symbol("l_L"), lR = f.symbol("l_R"), kL = f.symbol("k_L"),
          kR = f.symbol("k_R"), ktL = f.symbol("k_tL"), ktR = f.symbol("k_tR"),
          ctL = f.symbol("c_tL"), ctR = f.symbol("c_tR"), Au = f.symbol("A_u"),
          Al = f.symbol("A_l"), Ru = f.symbol("R_u"), Rl = f.symbol("R_l");
  const V minus_one = f.constant(-1);
  // Δ = T q (docs/MODEL.md §1); a_A = [−A_u, A_l], a_B = [A_l, −A_u] (§3.4).
  const V T[2][4] = {{minus_one, f.neg(lL), one, zero}, {minus_one, lR, zero, one}};
  const V a[2][2] = {{f.neg(Au), Al}, {Al, f.neg(Au)}};
  const V cv = f.add(f.mul(f.mul(Au, Au), Ru), f.mul(f.mul(Al, Al), Rl));  // valve damping
  const V ks[2] = {kL, kR}, kt[2] = {ktL, ktR}, ct[2] = {ctL, ctR};
  const V mass[4] = {ms, Ir, muL, muR};

  std::array<std::array<V, 4>, 2> u;  // u_X = Tᵀ a_X
  for (int X = 0; X < 2; ++X) {
    for (int i = 0; i < 4; ++i) {
      V s = zero;
      for (int st = 0; st < 2; ++st) {
        if (!f.is_zero(T[st][i])) s = f.add(s, f.mul(T[st][i], a[X][st]));
      }
      u[X][i] = s;
    }
  }
  // Stiffness and damping matrices K = Tᵀ K_s T + K_t + Σ g0 u uᵀ, C = Tᵀ C_v T + C_t + Σ g1 u uᵀ.
  V K[4][4], Cd[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      V k = zero, c = zero;
      for (int st = 0; st < 2; ++st) {
        if (f.is_zero(T[st][i]) || f.is_zero(T[st][j])) continue;
        const V tt = f.mul(T[st][i], T[st][j]);
        k = f.add(k, f.mul(tt, ks[st]));
        c = f.add(c, f.mul(tt, cv));
      }
      if (i == j && i >= 2) {
        k = f.add(k, kt[i - 2]);
        c = f.add(c, ct[i - 2]);
      }
      for (int X = 0; X < 2; ++X) {
        const V uu = f.mul(u[X][i], u[X][j]);
        k = f.add(k, f.mul(g[X][0], uu));
        c = f.add(c, f.mul(g[X][1], uu));
      }
      K[i][j] = k;
      Cd[i][j] = c;
    }
  }
  // M⁻¹ by Woodbury (see the file comment).
  V inv_mass[4], Y[4][2], W[2][2];
  for (int i = 0; i < 4; ++i) inv_mass[i] = f.div(one, mass[i]);
  for (int i = 0; i < 4; ++i) {
    for (int X = 0; X < 2; ++X) Y[i][X] = f.mul(u[X][i], inv_mass[i]);
  }
  for (int X = 0; X < 2; ++X) {
    for (int Z = 0; Z < 2; ++Z) {
      V s = zero;
      for (int i = 0; i < 4; ++i) s = f.add(s, f.mul(u[X][i], Y[i][Z]));
      W[X][Z] = s;
    }
  }
  const V S00 = f.add(one, f.mul(g[0][2], W[0][0])), S01 = f.mul(g[0][2], W[0][1]),
          S10 = f.mul(g[1][2], W[1][0]), S11 = f.add(one, f.mul(g[1][2], W[1][1]));
  const V det_S = f.sub(f.mul(S00, S11), f.mul(S01, S10));
  // H = S⁻¹ G2 = adj(S) G2 / det S.
  const V inv_det = f.div(one, det_S);
  const V H[2][2] = {
      {f.mul(f.mul(S11, g[0][2]), inv_det), f.neg(f.mul(f.mul(S01, g[1][2]), inv_det))},
      {f.neg(f.mul(f.mul(S10, g[0][2]), inv_det)), f.mul(f.mul(S00, g[1][2]), inv_det)}};
  V Minv[4][4];
  for (int i = 0; i < 4; ++i) {
    V YH[2];
    for (int Z = 0; Z < 2; ++Z) YH[Z] = f.add(f.mul(Y[i][0], H[0][Z]), f.mul(Y[i][1], H[1][Z]));
    for (int j = 0; j < 4; ++j) {
      const V corr = f.add(f.mul(YH[0], Y[j][0]), f.mul(YH[1], Y[j][1]));
      Minv[i][j] = i == j ? f.sub(inv_mass[i], corr) : f.neg(corr);
    }
  }

  // Generalised forces as affine rows: M q'' = −K q − C q' + K_r u + C_r u' − Σ u_X p_sp,X.
  // With q' = v + E u (E = M⁻¹ C_r): M v' = −K q − C v + (K_r − C E) u − Σ u_X p_sp,X.
  V E[4][3];
  for (int i = 0; i < 4; ++i) {
    E[i][0] = f.mul(Minv[i][2], ctL);  // C_r: c_tL z_rL' on z_uL, c_tR z_rR' on z_uR
    E[i][1] = f.mul(Minv[i][3], ctR);
    E[i][2] = zero;
  }
  std::array<Row, 4> force;  // right-hand side of M v' = force
  for (int i = 0; i < 4; ++i) {
    Row r = row();
    for (int j = 0; j < 4; ++j) {
      r[kX + j] = f.neg(K[i][j]);
      r[kX + 4 + j] = f.neg(Cd[i][j]);
    }
    for (int w = 0; w < 3; ++w) {
      V ce = zero;  // (C E)_iw
      for (int j = 0; j < 4; ++j) ce = f.add(ce, f.mul(Cd[i][j], E[j][w]));
      r[kU + w] = f.neg(ce);
    }
    if (i == 2) r[kU + 0] = f.add(r[kU + 0], ktL);  // K_r: tyre stiffness on the road input
    if (i == 3) r[kU + 1] = f.add(r[kU + 1], ktR);
    if (i == 1) r[kU + 2] = f.add(r[kU + 2], one);  // e_θ M_x
    for (int X = 0; X < 2; ++X) r[kP + X] = f.neg(u[X][i]);
    force[i] = r;
  }
  std::array<Row, 4> q, qd, vd, qdd;
  for (int i = 0; i < 4; ++i) {
    q[i] = row();
    q[i][kX + i] = one;
    qd[i] = row();
    qd[i][kX + 4 + i] = one;
    for (int w = 0; w < 3; ++w) qd[i][kU + w] = E[i][w];
  }
  for (int i = 0; i < 4; ++i) {
    std::array<V, 4> w{Minv[i][0], Minv[i][1], Minv[i][2], Minv[i][3]};
    vd[i] = combination(w, force);
    qdd[i] = vd[i];  // q'' = v' + E u'
    for (int k = 0; k < 3; ++k) qdd[i][kUd + k] = f.add(qdd[i][kUd + k], E[i][k]);
  }
  std::array<V, 4> Trow[2];
  for (int st = 0; st < 2; ++st) {
    for (int i = 0; i < 4; ++i) Trow[st][i] = T[st][i];
  }
  Row delta[2], delta_d[2], force_strut[2];
  for (int st = 0; st < 2; ++st) {
    delta[st] = combination(Trow[st], q);
    delta_d[st] = combination(Trow[st], qd);
  }
  // Branch pressures p_X = g2 ξ'' + g1 ξ' + g0 ξ + p_sp,X (docs/MODEL.md §3.4).
  Row pressure[2];
  for (int X = 0; X < 2; ++X) {
    pressure[X] = row();
    axpy(pressure[X], g[X][2], combination(u[X], qdd));
    axpy(pressure[X], g[X][1], combination(u[X], qd));
    axpy(pressure[X], g[X][0], combination(u[X], q));
    pressure[X][kP + X] = f.add(pressure[X][kP + X], one);
  }
  // Strut force F = K_s Δ + C_v Δ' + a_A p_A + a_B p_B (docs/MODEL.md §2, §3.4).
  for (int st = 0; st < 2; ++st) {
    force_strut[st] = row();
    axpy(force_strut[st], ks[st], delta[st]);
    axpy(force_strut[st], cv, delta_d[st]);
    for (int X = 0; X < 2; ++X) axpy(force_strut[st], a[X][st], pressure[X]);
  }
  // Dynamic tyre force F_t = k_t (z_r − z_u) + c_t (z_r' − z_u') (docs/MODEL.md §2).
  Row tyre[2];
  for (int w = 0; w < 2; ++w) {
    tyre[w] = row();
    axpy(tyre[w], f.neg(kt[w]), q[2 + w]);
    axpy(tyre[w], f.neg(ct[w]), qd[2 + w]);
    tyre[w][kU + w] = f.add(tyre[w][kU + w], kt[w]);
    tyre[w][kUd + w] = f.add(tyre[w][kUd + w], ct[w]);
  }

  RingMechanicalStateSpace<Field> out;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) out.A[i][j] = zero;
    for (int w = 0; w < 3; ++w) out.B[i][w] = zero;
  }
  for (int i = 0; i < 4; ++i) {
    // q' = v + E u.
    out.A[i][4 + i] = one;
    for (int w = 0; w < 3; ++w) out.B[i][w] = E[i][w];
    for (int j = 0; j < 8; ++j) out.A[4 + i][j] = vd[i][kX + j];
    for (int w = 0; w < 3; ++w) out.B[4 + i][w] = vd[i][kU + w];
    for (int X = 0; X < 2; ++X) {
      out.coupling[X][i] = vd[i][kP + X];
      out.xi[X][i] = u[X][i];
    }
  }
  const Row* outputs[9] = {&q[0],           &q[1],           &qdd[0],  &delta[0], &delta[1],
                           &force_strut[0], &force_strut[1], &tyre[0], &tyre[1]};
  for (int o = 0; o < 9; ++o) {
    const Row& r = *outputs[o];
    for (int j = 0; j < 8; ++j) out.C[o][j] = r[kX + j];
    for (int w = 0; w < 3; ++w) {
      out.D[o][w] = r[kU + w];
      out.D1[o][w] = r[kUd + w];
    }
    for (int X = 0; X < 2; ++X) out.output[X][o] = r[kP + X];
  }
  return out;
}

/// Names of the generated evaluator's branch inputs, after the host parameters.
inline const std::array<std::string, 6>& mechanical_state_space_branch_inputs() {
  static const std::array<std::string, 6> names{"A_g0", "A_g1", "A_g2", "B_g0", "B_g1", "B_g2"};
  return names;
}

}  // namespace hisnet::symbolic
