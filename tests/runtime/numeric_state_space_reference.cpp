// The half-car state space assembled numerically with Eigen (dynamic matrices, Cholesky solves):
// the implementation hisnet used before the mechanical part was generated in closed form, kept
// as the independent reference the generated evaluator is tested against.
#include "tests/runtime/numeric_state_space_reference.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/vehicle/branch_realisation.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/his_geometry.h"

namespace hisnet::testing {

using namespace hisnet::runtime;  // NOLINT: a test-only re-implementation of runtime code

namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// A quantity linear in (x, u, u'): value = C x + D u + D1 u'.
struct Affine {
  MatrixXd C, D, D1;
};

Affine combine(const Eigen::Ref<const MatrixXd>& w1, const Affine& a,
               const Eigen::Ref<const MatrixXd>& w2, const Affine& b) {
  return {w1 * a.C + w2 * b.C, w1 * a.D + w2 * b.D, w1 * a.D1 + w2 * b.D1};
}

// Power of two closest to value (exact diagonal scaling).
double nearest_power_of_two(double value) { return std::exp2(std::round(std::log2(value))); }

}  // namespace

StateSpace numeric_half_car_state_space(const VehicleParameters& p, const BranchOperator& branch_A,
                                        const BranchOperator& branch_B) {
  p.validate();
  for (const double mass : {p.m_s, p.I_r, p.m_uL, p.m_uR}) {
    if (!(mass > 0.0)) throw ModelError("half-car: masses and inertia must be positive");
  }
  const HisGeometry g = his_geometry(p);
  const BranchSplit splits[2] = {split_branch(branch_A, "branch A"),
                                 split_branch(branch_B, "branch B")};
  const Eigen::Vector2d a[2] = {g.a_A, g.a_B};
  const char* labels[2] = {"A", "B"};

  // Second-order form M q'' + C q' + K q + sum T^T a p_sp = K_r u + C_r u' (docs/MODEL.md §2,
  // §3.4).
  Eigen::Matrix4d M = Eigen::Vector4d(p.m_s, p.I_r, p.m_uL, p.m_uR).asDiagonal();
  Eigen::Matrix4d C = g.T.transpose() * g.C_v * g.T;
  C.diagonal() += Eigen::Vector4d(0.0, 0.0, p.c_tL, p.c_tR);
  Eigen::Matrix4d K = g.T.transpose() * g.K_s * g.T;
  K.diagonal() += Eigen::Vector4d(0.0, 0.0, p.k_tL, p.k_tR);
  for (int X = 0; X < 2; ++X) {
    const Eigen::RowVector4d aT = a[X].transpose() * g.T;  // xi_X = a_X^T T q
    const Eigen::Matrix4d P = aT.transpose() * aT;
    M += splits[X].g2 * P;  // inertance -> mass
    C += splits[X].g1 * P;  // resistance -> damping
    K += splits[X].g0 * P;  // compliance -> stiffness
  }
  const Eigen::LLT<Eigen::Matrix4d> mass(M);
  if (mass.info() != Eigen::Success) {
    throw ModelError("half-car: the s^2 terms of the branch operators (g2_A = " +
                     format_number(splits[0].g2) + ", g2_B = " + format_number(splits[1].g2) +
                     " Pa s^2/m^3) make the mass matrix not positive definite");
  }
  Eigen::Matrix<double, 4, 3> Kr = Eigen::Matrix<double, 4, 3>::Zero();
  Kr(2, half_car::kZrL) = p.k_tL;
  Kr(3, half_car::kZrR) = p.k_tR;
  Kr(1, half_car::kMx) = 1.0;  // e_theta M_x
  Eigen::Matrix<double, 4, 3> Cr = Eigen::Matrix<double, 4, 3>::Zero();
  Cr(2, half_car::kZrL) = p.c_tL;
  Cr(3, half_car::kZrR) = p.c_tR;
  // Substitution v = q' - E u, E = M^-1 C_r: M v' = -K q - C (v + E u) - ... + K_r u (no u').
  const Eigen::Matrix<double, 4, 3> E = mass.solve(Cr);

  const BranchRealisation real[2] = {realise_branch_remainder(splits[0]),
                                     realise_branch_remainder(splits[1])};
  const Index nb[2] = {real[0].A.rows(), real[1].A.rows()};
  const Index n = 8 + nb[0] + nb[1];

  StateSpace ss;
  ss.A = MatrixXd::Zero(n, n);
  ss.B = MatrixXd::Zero(n, 3);
  ss.A.block(0, 4, 4, 4).setIdentity();
  ss.A.block(4, 0, 4, 4) = -mass.solve(K);
  ss.A.block(4, 4, 4, 4) = -mass.solve(C);
  ss.B.topRows(4) = E;
  ss.B.middleRows(4, 4) = mass.solve(Kr - C * E);
  for (const auto name : half_car::kMechanicalStateNames) ss.state_names.emplace_back(name);

  MatrixXd branch_output[2];  // p_sp,X = branch_output[X] * x
  Index offset = 8;
  for (int X = 0; X < 2; ++X) {
    branch_output[X] = MatrixXd::Zero(1, n);
    if (nb[X] == 0) continue;
    const Eigen::RowVector4d aT = a[X].transpose() * g.T;
    const MatrixXd to_velocity = -mass.solve(aT.transpose() * real[X].C);  // 4 x nb
    const MatrixXd from_position = real[X].B * aT;                         // nb x 4
    // eta = d eta~ with d balancing the two coupling blocks of A (exact power of two).
    const double d = nearest_power_of_two(std::sqrt(from_position.norm() / to_velocity.norm()));
    ss.A.block(4, offset, 4, nb[X]) = to_velocity * d;
    ss.A.block(offset, 0, nb[X], 4) = from_position / d;
    ss.A.block(offset, offset, nb[X], nb[X]) = real[X].A;
    branch_output[X].block(0, offset, 1, nb[X]) = real[X].C * d;
    for (Index i = 0; i < nb[X]; ++i) {
      ss.state_names.push_back(std::string("eta_") + labels[X] + std::to_string(i + 1));
    }
    offset += nb[X];
  }

  // Kinematics as functions of (x, u, u').
  const MatrixXd zero_u = MatrixXd::Zero(4, 3);
  const Affine q{MatrixXd::Identity(4, n), zero_u, zero_u};
  Affine qd{MatrixXd::Zero(4, n), E, zero_u};
  qd.C.block(0, 4, 4, 4).setIdentity();
  const Affine qdd{ss.A.middleRows(4, 4), ss.B.middleRows(4, 4), E};  // q'' = v' + E u'

  const Affine delta{g.T * q.C, g.T * q.D, g.T * q.D1};
  const Affine delta_dot{g.T * qd.C, g.T * qd.D, g.T * qd.D1};
  // Total strut force F = K_s Delta + C_v Delta' + sum_X a_X p_X (docs/MODEL.md §2, §3.4),
  // p_X = g2 xi'' + g1 xi' + g0 xi + p_sp.
  Affine force = combine(g.K_s, delta, g.C_v, delta_dot);
  for (int X = 0; X < 2; ++X) {
    const Eigen::RowVector4d aT = a[X].transpose() * g.T;
    Affine pressure = combine(splits[X].g2 * aT, qdd, splits[X].g1 * aT, qd);
    pressure = combine(MatrixXd::Identity(1, 1), pressure, splits[X].g0 * aT, q);
    pressure.C += branch_output[X];
    force = combine(MatrixXd::Identity(2, 2), force, a[X], pressure);
  }

  ss.C = MatrixXd::Zero(9, n);
  ss.D = MatrixXd::Zero(9, 3);
  ss.D1 = MatrixXd::Zero(9, 3);
  auto set_row = [&](int row, const Affine& value, Index r) {
    ss.C.row(row) = value.C.row(r);
    ss.D.row(row) = value.D.row(r);
    ss.D1.row(row) = value.D1.row(r);
  };
  set_row(half_car::kZs, q, 0);
  set_row(half_car::kTheta, q, 1);
  set_row(half_car::kZddS, qdd, 0);
  set_row(half_car::kDeltaL, delta, 0);
  set_row(half_car::kDeltaR, delta, 1);
  set_row(half_car::kFL, force, 0);
  set_row(half_car::kFR, force, 1);
  // Dynamic tyre force F_t = k_t (z_r - z_u) + c_t (z_r' - z_u') (docs/MODEL.md §2).
  const double kt[2] = {p.k_tL, p.k_tR}, ct[2] = {p.c_tL, p.c_tR};
  for (int i = 0; i < 2; ++i) {
    const int row = i == 0 ? half_car::kFtL : half_car::kFtR;
    const int wheel = 2 + i;
    ss.C.row(row) = -kt[i] * q.C.row(wheel) - ct[i] * qd.C.row(wheel);
    ss.D.row(row) = -ct[i] * qd.D.row(wheel);
    ss.D(row, i) += kt[i];
    ss.D1(row, i) = ct[i];
  }
  for (const auto name : half_car::kInputNames) ss.input_names.emplace_back(name);
  for (const auto name : half_car::kOutputNames) ss.output_names.emplace_back(name);
  validate_state_space(ss);
  return ss;
}

}  // namespace hisnet::testing
