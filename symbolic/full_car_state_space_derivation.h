#pragma once
/// \file
/// The mechanical part of the 7-DOF full car's state space (docs/MODEL.md §2.1, §3.8) in closed
/// form, written once over a field like the half car's (half_car_state_space_derivation.h), so
/// that the GiNaC closed form (symbolic/full_car_state_space.cpp) and the generated evaluator
/// (generated/full_car_state_space.cpp) come from one operation sequence.
///
/// The HIS is a set of *star* pipelines (the accumulator-branch layouts, cross-axle and
/// per-axle): each chamber feeds the pipeline's node through its damper valve (R_u at an upper
/// chamber, R_l at a lower one) and the node feeds the branch G_X = g2 s² + g1 s + g0 + G_sp(s)
/// to the reference. Every chamber is a port of exactly one pipeline, so the valves act on each
/// strut as the damping c_v = A_u² R_u + A_l² R_l, and the branch of pipeline X sees the volume
/// ξ_X = a_Xᵀ Δ = u_Xᵀ q with a_X the signed areas of its chambers (−A_u upper, +A_l lower,
/// docs/MODEL.md §3.8) and u_X = Tᵀ a_X. g2 u uᵀ enters the mass matrix, g1 u uᵀ the damping,
/// g0 u uᵀ the stiffness; the strictly proper remainder is realised by the runtime
/// (p_sp,X = c_X η_X, η_X' = A_X η_X + b_X ξ_X) and couples back through `coupling` and `output`.
///
/// States x = [q, v], q = [z_s, θ, φ, z_uFL, z_uFR, z_uRL, z_uRR], v = q' − E u, E = M⁻¹ C_r;
/// inputs u = [z_rFL, z_rFR, z_rRL, z_rRR, M_x, M_y]; outputs y = C x + D u + D1 u' + Σ_X
/// output_X p_sp,X in runtime/vehicle/full_car_port_model.h's order (z_s, θ, φ, z̈_s, Δ_i, F_i,
/// F_ti). M⁻¹ = M0⁻¹ − Y (I + G2 W)⁻¹ G2 Yᵀ (Woodbury, Y = M0⁻¹ U, W = Uᵀ Y): a P×P solve for
/// P pipelines, by elimination without pivoting. For G2 ≥ 0 every leading block I + G2_k W_k
/// has det(I + G2_k W_k) = det(I + G2_k^½ W_k G2_k^½) ≥ 1 (Sylvester; W_k is a Gram matrix), so
/// every pivot, a ratio of consecutive leading minors, is ≥ 1. A negative g2 (an active branch)
/// voids that: the runtime takes such branches to the numeric assembly instead.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace hisnet::symbolic {

/// Which chamber of each corner (FL, FR, RL, RR) a star pipeline links: 0 none, 1 the upper
/// (annulus), 2 the lower (full bore).
using FullCarStarPipeline = std::array<int, 4>;

/// Pipeline A: FL and RL upper with FR and RR lower; B the mirror (docs/MODEL.md §3.8).
inline std::vector<FullCarStarPipeline> cross_axle_star_layout() {
  return {{1, 2, 1, 2}, {2, 1, 2, 1}};
}
/// The paper's circuit on each axle: front A, front B, rear A, rear B.
inline std::vector<FullCarStarPipeline> per_axle_star_layout() {
  return {{1, 2, 0, 0}, {2, 1, 0, 0}, {0, 0, 1, 2}, {0, 0, 2, 1}};
}

/// The generated evaluator's host inputs, in order (runtime::FullCarParameters, the areas and
/// the valves).
inline const std::vector<std::string>& full_car_host_parameters() {
  static const std::vector<std::string> names{"m_s",  "I_x",  "I_y", "a",   "b",    "l_f",  "l_r",
                                              "m_uf", "m_ur", "k_f", "k_r", "k_tf", "k_tr", "c_tf",
                                              "c_tr", "A_u",  "A_l", "R_u", "R_l"};
  return names;
}

/// The branch inputs of `pipelines` star pipelines after the host's: A_g0, A_g1, A_g2, B_g0, ...
inline std::vector<std::string> full_car_branch_inputs(std::size_t pipelines) {
  std::vector<std::string> names;
  for (std::size_t X = 0; X < pipelines; ++X) {
    for (int k = 0; k < 3; ++k) {
      names.push_back(std::string(1, static_cast<char>('A' + X)) + "_g" + std::to_string(k));
    }
  }
  return names;
}

template <class Field>
struct RingFullCarStateSpace {
  using V = typename Field::Value;
  using Matrix = std::vector<std::vector<V>>;
  Matrix A, B, C, D, D1;  ///< 14×14, 14×6, 16×14, 16×6, 16×6
  Matrix xi;              ///< P×7: ξ_X = Σ_i xi[X][i] q_i
  Matrix coupling;        ///< P×7: v_i' gains coupling[X][i] p_sp,X
  Matrix output;          ///< P×16: y_o gains output[X][o] p_sp,X
};

/// g[X] = {g0, g1, g2} of pipeline X of `layout`. Host parameters by the names of
/// full_car_host_parameters().
template <class Field>
RingFullCarStateSpace<Field> derive_full_car_state_space_in(
    Field& f, const std::vector<FullCarStarPipeline>& layout,
    const std::vector<std::array<typename Field::Value, 3>>& g) {
  using V = typename Field::Value;
  constexpr int kDof = 7, kStruts = 4, kIn = 6, kOut = 16;
  const int P = static_cast<int>(layout.size());
  // The valve damping c_v below needs every chamber to be a port of exactly one pipeline.
  for (int st = 0; st < kStruts; ++st) {
    int upper = 0, lower = 0;
    for (const FullCarStarPipeline& X : layout) {
      upper += X[static_cast<std::size_t>(st)] == 1;
      lower += X[static_cast<std::size_t>(st)] == 2;
    }
    if (upper != 1 || lower != 1 || g.size() != layout.size()) {
      throw std::invalid_argument(
          "full-car star layout: every chamber must be the port of exactly one pipeline, with "
          "one branch per pipeline");
    }
  }
  // An affine quantity: coefficients on x (14), u (6), u' (6) and p_sp (P).
  constexpr int kX = 0, kU = 2 * kDof, kUd = kU + kIn, kP = kUd + kIn;
  const int kN = kP + P;
  using Row = std::vector<V>;
  const V zero = f.zero(), one = f.one();
  auto row = [&] { return Row(static_cast<std::size_t>(kN), zero); };
  auto axpy = [&](Row& acc, const V& w, const Row& r) {  // acc += w r
    if (f.is_zero(w)) return;
    for (int k = 0; k < kN; ++k) {
      if (!f.is_zero(r[k])) acc[k] = f.add(acc[k], f.mul(w, r[k]));
    }
  };
  auto combination = [&](const std::vector<V>& w, const std::vector<Row>& r) {
    Row acc = row();
    for (std::size_t i = 0; i < w.size(); ++i) axpy(acc, w[i], r[i]);
    return acc;
  };

  const V ms = f.symbol("m_s"), Ix = f.symbol("I_x"), Iy = f.symbol("I_y"), a = f.symbol("a"),
          b = f.symbol("b"), lf = f.symbol("l_f"), lr = f.symbol("l_r"), muf = f.symbol("m_uf"),
          mur = f.symbol("m_ur"), kf = f.symbol("k_f"), kr = f.symbol("k_r"),
          ktf = f.symbol("k_tf"), ktr = f.symbol("k_tr"), ctf = f.symbol("c_tf"),
          ctr = f.symbol("c_tr"), Au = f.symbol("A_u"), Al = f.symbol("A_l"), Ru = f.symbol("R_u"),
          Rl = f.symbol("R_l");
  const V minus_one = f.constant(-1);
  // Δ_i = z_u,i − z_s − y_i θ − x_i φ: y = +l left, −l right; x = +a front, −b rear (§2.1).
  const V y[kStruts] = {lf, f.neg(lf), lr, f.neg(lr)};
  const V x[kStruts] = {a, a, f.neg(b), f.neg(b)};
  std::vector<std::vector<V>> T(kStruts, std::vector<V>(kDof, zero));
  for (int i = 0; i < kStruts; ++i) {
    T[i][0] = minus_one;
    T[i][1] = f.neg(y[i]);
    T[i][2] = f.neg(x[i]);
    T[i][3 + i] = one;
  }
  const V cv = f.add(f.mul(f.mul(Au, Au), Ru), f.mul(f.mul(Al, Al), Rl));  // valve damping
  const V ks[kStruts] = {kf, kf, kr, kr}, kt[kStruts] = {ktf, ktf, ktr, ktr},
          ct[kStruts] = {ctf, ctf, ctr, ctr};
  const V mass[kDof] = {ms, Ix, Iy, muf, muf, mur, mur};

  // a_X: the signed areas of pipeline X's chambers; u_X = Tᵀ a_X.
  std::vector<std::vector<V>> area(P, std::vector<V>(kStruts, zero));
  std::vector<std::vector<V>> u(P, std::vector<V>(kDof, zero));
  for (int X = 0; X < P; ++X) {
    for (int st = 0; st < kStruts; ++st) {
      const int c = layout[static_cast<std::size_t>(X)][static_cast<std::size_t>(st)];
      area[X][st] = c == 1 ? f.neg(Au) : c == 2 ? Al : zero;
    }
    for (int i = 0; i < kDof; ++i) {
      V s = zero;
      for (int st = 0; st < kStruts; ++st) {
        if (!f.is_zero(T[st][i]) && !f.is_zero(area[X][st])) {
          s = f.add(s, f.mul(T[st][i], area[X][st]));
        }
      }
      u[X][i] = s;
    }
  }
  // K = Tᵀ K_s T + K_t + Σ g0 u uᵀ, C = Tᵀ C_v T + C_t + Σ g1 u uᵀ.
  std::vector<std::vector<V>> K(kDof, std::vector<V>(kDof, zero)), Cd = K;
  for (int i = 0; i < kDof; ++i) {
    for (int j = 0; j < kDof; ++j) {
      V k = zero, c = zero;
      for (int st = 0; st < kStruts; ++st) {
        if (f.is_zero(T[st][i]) || f.is_zero(T[st][j])) continue;
        const V tt = f.mul(T[st][i], T[st][j]);
        k = f.add(k, f.mul(tt, ks[st]));
        c = f.add(c, f.mul(tt, cv));
      }
      if (i == j && i >= 3) {
        k = f.add(k, kt[i - 3]);
        c = f.add(c, ct[i - 3]);
      }
      for (int X = 0; X < P; ++X) {
        if (f.is_zero(u[X][i]) || f.is_zero(u[X][j])) continue;
        const V uu = f.mul(u[X][i], u[X][j]);
        k = f.add(k, f.mul(g[X][0], uu));
        c = f.add(c, f.mul(g[X][1], uu));
      }
      K[i][j] = k;
      Cd[i][j] = c;
    }
  }
  // M⁻¹ by Woodbury (file comment): H = (I + G2 W)⁻¹ G2, solved column by column.
  std::vector<V> inv_mass(kDof);
  for (int i = 0; i < kDof; ++i) inv_mass[i] = f.div(one, mass[i]);
  std::vector<std::vector<V>> Y(kDof, std::vector<V>(P, zero));
  for (int i = 0; i < kDof; ++i) {
    for (int X = 0; X < P; ++X) Y[i][X] = f.mul(u[X][i], inv_mass[i]);
  }
  std::vector<std::vector<V>> S(P, std::vector<V>(P, zero)), H(P, std::vector<V>(P, zero));
  bool any_g2 = false;
  for (int X = 0; X < P; ++X) {
    any_g2 = any_g2 || !f.is_zero(g[X][2]);
    for (int Z = 0; Z < P; ++Z) {
      V w = zero;
      for (int i = 0; i < kDof; ++i) {
        if (!f.is_zero(u[X][i]) && !f.is_zero(Y[i][Z])) w = f.add(w, f.mul(u[X][i], Y[i][Z]));
      }
      S[X][Z] = f.mul(g[X][2], w);
      if (X == Z) S[X][Z] = f.add(one, S[X][Z]);
      H[X][Z] = X == Z ? g[X][2] : zero;  // right-hand side G2, overwritten by the solution
    }
  }
  if (any_g2) {
    for (int k = 0; k < P; ++k) {  // forward elimination, no pivoting (see the file comment)
      const V inv_pivot = f.div(one, S[k][k]);
      for (int r = k + 1; r < P; ++r) {
        if (f.is_zero(S[r][k])) continue;
        const V m = f.mul(S[r][k], inv_pivot);
        for (int c = k + 1; c < P; ++c) S[r][c] = f.sub(S[r][c], f.mul(m, S[k][c]));
        for (int c = 0; c < P; ++c) {
          if (!f.is_zero(H[k][c])) H[r][c] = f.sub(H[r][c], f.mul(m, H[k][c]));
        }
        S[r][k] = zero;
      }
    }
    for (int k = P - 1; k >= 0; --k) {  // back substitution
      for (int c = 0; c < P; ++c) {
        V s = H[k][c];
        for (int j = k + 1; j < P; ++j) {
          if (!f.is_zero(S[k][j]) && !f.is_zero(H[j][c])) s = f.sub(s, f.mul(S[k][j], H[j][c]));
        }
        H[k][c] = f.is_zero(s) ? zero : f.div(s, S[k][k]);
      }
    }
  }
  std::vector<std::vector<V>> Minv(kDof, std::vector<V>(kDof, zero));
  for (int i = 0; i < kDof; ++i) {
    std::vector<V> YH(P, zero);
    for (int Z = 0; Z < P; ++Z) {
      for (int X = 0; X < P; ++X) {
        if (!f.is_zero(Y[i][X]) && !f.is_zero(H[X][Z]))
          YH[Z] = f.add(YH[Z], f.mul(Y[i][X], H[X][Z]));
      }
    }
    for (int j = 0; j < kDof; ++j) {
      V corr = zero;
      for (int Z = 0; Z < P; ++Z) {
        if (!f.is_zero(YH[Z]) && !f.is_zero(Y[j][Z])) corr = f.add(corr, f.mul(YH[Z], Y[j][Z]));
      }
      Minv[i][j] = i == j ? f.sub(inv_mass[i], corr) : f.neg(corr);
    }
  }

  // M q'' = −K q − C q' + K_r u + C_r u' − Σ u_X p_sp,X; with q' = v + E u (E = M⁻¹ C_r):
  // M v' = −K q − C v + (K_r − C E) u − Σ u_X p_sp,X.
  std::vector<std::vector<V>> E(kDof, std::vector<V>(kIn, zero));
  for (int i = 0; i < kDof; ++i) {
    for (int w = 0; w < kStruts; ++w) E[i][w] = f.mul(Minv[i][3 + w], ct[w]);
  }
  std::vector<Row> force(kDof);  // right-hand side of M v' = force
  for (int i = 0; i < kDof; ++i) {
    Row r = row();
    for (int j = 0; j < kDof; ++j) {
      r[kX + j] = f.neg(K[i][j]);
      r[kX + kDof + j] = f.neg(Cd[i][j]);
    }
    for (int w = 0; w < kIn; ++w) {
      V ce = zero;  // (C E)_iw
      for (int j = 0; j < kDof; ++j) {
        if (!f.is_zero(Cd[i][j]) && !f.is_zero(E[j][w])) ce = f.add(ce, f.mul(Cd[i][j], E[j][w]));
      }
      r[kU + w] = f.neg(ce);
    }
    if (i >= 3) r[kU + i - 3] = f.add(r[kU + i - 3], kt[i - 3]);  // K_r: tyre on its road
    if (i == 1) r[kU + 4] = f.add(r[kU + 4], one);                // e_θ M_x
    if (i == 2) r[kU + 5] = f.add(r[kU + 5], one);                // e_φ M_y
    for (int X = 0; X < P; ++X) r[kP + X] = f.neg(u[X][i]);
    force[i] = r;
  }
  std::vector<Row> q(kDof), qd(kDof), vd(kDof), qdd(kDof);
  for (int i = 0; i < kDof; ++i) {
    q[i] = row();
    q[i][kX + i] = one;
    qd[i] = row();
    qd[i][kX + kDof + i] = one;
    for (int w = 0; w < kIn; ++w) qd[i][kU + w] = E[i][w];
  }
  for (int i = 0; i < kDof; ++i) {
    vd[i] = combination(Minv[i], force);
    qdd[i] = vd[i];  // q'' = v' + E u'
    for (int w = 0; w < kIn; ++w) qdd[i][kUd + w] = f.add(qdd[i][kUd + w], E[i][w]);
  }
  std::vector<Row> delta(kStruts), delta_d(kStruts), strut(kStruts), tyre(kStruts);
  for (int st = 0; st < kStruts; ++st) {
    delta[st] = combination(T[st], q);
    delta_d[st] = combination(T[st], qd);
  }
  // Branch pressures p_X = g2 ξ'' + g1 ξ' + g0 ξ + p_sp,X (docs/MODEL.md §3.4).
  std::vector<Row> pressure(P);
  for (int X = 0; X < P; ++X) {
    pressure[X] = row();
    axpy(pressure[X], g[X][2], combination(u[X], qdd));
    axpy(pressure[X], g[X][1], combination(u[X], qd));
    axpy(pressure[X], g[X][0], combination(u[X], q));
    pressure[X][kP + X] = f.add(pressure[X][kP + X], one);
  }
  // Strut force F = K_s Δ + C_v Δ' + Σ_X a_X p_X; tyre force F_t = k_t (z_r − z_u) + c_t (z_r' −
  // z_u') (docs/MODEL.md §2.1).
  for (int st = 0; st < kStruts; ++st) {
    strut[st] = row();
    axpy(strut[st], ks[st], delta[st]);
    axpy(strut[st], cv, delta_d[st]);
    for (int X = 0; X < P; ++X) axpy(strut[st], area[X][st], pressure[X]);
    tyre[st] = row();
    axpy(tyre[st], f.neg(kt[st]), q[3 + st]);
    axpy(tyre[st], f.neg(ct[st]), qd[3 + st]);
    tyre[st][kU + st] = f.add(tyre[st][kU + st], kt[st]);
    tyre[st][kUd + st] = f.add(tyre[st][kUd + st], ct[st]);
  }

  RingFullCarStateSpace<Field> out;
  auto matrix = [&](int r, int c) {
    return typename RingFullCarStateSpace<Field>::Matrix(r, std::vector<V>(c, zero));
  };
  out.A = matrix(2 * kDof, 2 * kDof);
  out.B = matrix(2 * kDof, kIn);
  out.C = matrix(kOut, 2 * kDof);
  out.D = matrix(kOut, kIn);
  out.D1 = matrix(kOut, kIn);
  out.xi = matrix(P, kDof);
  out.coupling = matrix(P, kDof);
  out.output = matrix(P, kOut);
  for (int i = 0; i < kDof; ++i) {
    out.A[i][kDof + i] = one;  // q' = v + E u
    for (int w = 0; w < kIn; ++w) out.B[i][w] = E[i][w];
    for (int j = 0; j < 2 * kDof; ++j) out.A[kDof + i][j] = vd[i][kX + j];
    for (int w = 0; w < kIn; ++w) out.B[kDof + i][w] = vd[i][kU + w];
    for (int X = 0; X < P; ++X) {
      out.coupling[X][i] = vd[i][kP + X];
      out.xi[X][i] = u[X][i];
    }
  }
  std::vector<const Row*> outputs{&q[0], &q[1], &q[2], &qdd[0]};
  for (int st = 0; st < kStruts; ++st) outputs.push_back(&delta[st]);
  for (int st = 0; st < kStruts; ++st) outputs.push_back(&strut[st]);
  for (int st = 0; st < kStruts; ++st) outputs.push_back(&tyre[st]);
  for (int o = 0; o < kOut; ++o) {
    const Row& r = *outputs[static_cast<std::size_t>(o)];
    for (int j = 0; j < 2 * kDof; ++j) out.C[o][j] = r[kX + j];
    for (int w = 0; w < kIn; ++w) {
      out.D[o][w] = r[kU + w];
      out.D1[o][w] = r[kUd + w];
    }
    for (int X = 0; X < P; ++X) out.output[X][o] = r[kP + X];
  }
  return out;
}

}  // namespace hisnet::symbolic
