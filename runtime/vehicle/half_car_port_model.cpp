#include "runtime/vehicle/half_car_port_model.h"

#include <cstddef>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/vehicle/half_car_layout.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/his_geometry.h"
#include "runtime/vehicle/port_geometry.h"
#include "runtime/vehicle/port_realisation.h"
#include "runtime/vehicle/port_split.h"

namespace hisnet::runtime {
namespace {

using Matrix43 = Eigen::Matrix<double, 4, 3>;

// One pipeline: its split, the realisation of its remainder, the area map A_e (2 x k) and
// U = T^T A_e (4 x k), and the balancing factor d of its states (eta = d eta~).
struct PipelineTerms {
  PortSplit split;
  PortRealisation real;
  Eigen::MatrixXd Ae, U;
  double d = 1.0;
};

// M q'' + Cd q' + K q = Kr u + Cr u' - sum_X U_X p_sp,X (docs/MODEL.md §2, §3.7).
struct Mechanics {
  Eigen::Matrix4d M, Cd, K, Minv;
  Matrix43 Kr, Cr, E;  // E = M^-1 Cr: v = q' - E u
};

Mechanics assemble_mechanics(const VehicleParameters& p, const HisGeometry& g,
                             const std::vector<PipelineTerms>& terms) {
  Mechanics m;
  m.M = Eigen::Vector4d(p.m_s, p.I_r, p.m_uL, p.m_uR).asDiagonal();
  m.K = g.T.transpose() * g.K_s * g.T;
  m.Cd.setZero();
  m.K(2, 2) += p.k_tL;
  m.K(3, 3) += p.k_tR;
  m.Cd(2, 2) += p.c_tL;
  m.Cd(3, 3) += p.c_tR;
  for (const PipelineTerms& t : terms) {
    m.M.noalias() += t.U * t.split.M2 * t.U.transpose();
    m.Cd.noalias() += t.U * t.split.M1 * t.U.transpose();
    m.K.noalias() += t.U * t.split.M0 * t.U.transpose();
  }
  const Eigen::LLT<Eigen::Matrix4d> llt(m.M);
  if (llt.info() != Eigen::Success) {
    const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(m.M).eigenvalues()(0);
    throw ModelError(
        "half-car: the s^2 terms of the port operators make the mass matrix not "
        "positive definite (smallest eigenvalue " +
        format_number(lowest) + ")");
  }
  m.Minv = llt.solve(Eigen::Matrix4d::Identity());
  m.Kr.setZero();
  m.Cr.setZero();
  m.Kr(2, 0) = p.k_tL;
  m.Kr(3, 1) = p.k_tR;
  m.Kr(1, 2) = 1.0;  // e_theta M_x
  m.Cr(2, 0) = p.c_tL;
  m.Cr(3, 1) = p.c_tR;
  m.E = m.Minv * m.Cr;
  return m;
}

// x' = A x + B u: q' = v + E u; M v' = -K q - Cd v + (Kr - Cd E) u - sum U C d eta~;
// eta~' = A_r eta~ + (B_r / d) U^T q.
void fill_state_equation(const Mechanics& m, std::vector<PipelineTerms>& terms, StateSpace& ss) {
  ss.A.topLeftCorner<4, 4>().setZero();
  ss.A.block<4, 4>(0, 4).setIdentity();
  ss.A.block<4, 4>(4, 0).noalias() = -m.Minv * m.K;
  ss.A.block<4, 4>(4, 4).noalias() = -m.Minv * m.Cd;
  ss.B.topRows<4>() = m.E;
  ss.B.middleRows<4>(4).noalias() = m.Minv * (m.Kr - m.Cd * m.E);
  Eigen::Index offset = 8;
  for (PipelineTerms& t : terms) {
    const Eigen::Index r = t.real.states();
    if (r == 0) continue;
    const Eigen::MatrixXd to_velocity = -m.Minv * t.U * t.real.C;      // 4 x r
    const Eigen::MatrixXd from_position = t.real.B * t.U.transpose();  // r x 4
    t.d = half_car_layout::balancing_factor(to_velocity.norm(), from_position.norm());
    ss.A.block(4, offset, 4, r) = t.d * to_velocity;
    ss.A.block(offset, 0, r, 4) = from_position / t.d;
    ss.A.block(offset, offset, r, r) = t.real.A;
    offset += r;
  }
}

// Outputs (half_car::kOutputNames): z_s, theta, zdd_s = v_0' + E_0 u', Delta = T q,
// F = K_s Delta + sum A_e (M2 U^T q'' + M1 U^T q' + M0 U^T q + C d eta~), F_t = k_t (z_r - z_u)
// + c_t (z_r' - z_u'), with q' = v + E u and q'' = v' + E u'.
void fill_outputs(const VehicleParameters& p, const HisGeometry& g, const Mechanics& m,
                  const std::vector<PipelineTerms>& terms, StateSpace& ss) {
  ss.C.setZero();
  ss.D.setZero();
  ss.D1.setZero();
  ss.C(half_car::kZs, 0) = 1.0;
  ss.C(half_car::kTheta, 1) = 1.0;
  ss.C.row(half_car::kZddS) = ss.A.row(4);
  ss.D.row(half_car::kZddS) = ss.B.row(4);
  ss.D1.row(half_car::kZddS) = m.E.row(0);
  ss.C.block<2, 4>(half_car::kDeltaL, 0) = g.T;
  // Strut forces: position, velocity and acceleration maps summed over the pipelines.
  Eigen::Matrix<double, 2, 4> L0 = g.K_s * g.T, L1 = Eigen::Matrix<double, 2, 4>::Zero(),
                              L2 = Eigen::Matrix<double, 2, 4>::Zero();
  Eigen::Index offset = 8;
  for (const PipelineTerms& t : terms) {
    L0.noalias() += t.Ae * t.split.M0 * t.U.transpose();
    L1.noalias() += t.Ae * t.split.M1 * t.U.transpose();
    L2.noalias() += t.Ae * t.split.M2 * t.U.transpose();
    const Eigen::Index r = t.real.states();
    if (r > 0) ss.C.block(half_car::kFL, offset, 2, r).noalias() = t.d * (t.Ae * t.real.C);
    offset += r;
  }
  auto forces = ss.C.middleRows<2>(half_car::kFL);
  forces.leftCols<4>() += L0;
  forces.middleCols<4>(4) += L1;
  forces.noalias() += L2 * ss.A.middleRows<4>(4);
  ss.D.middleRows<2>(half_car::kFL).noalias() = L2 * ss.B.middleRows<4>(4) + L1 * m.E;
  ss.D1.middleRows<2>(half_car::kFL).noalias() = L2 * m.E;
  const double kt[2] = {p.k_tL, p.k_tR}, ct[2] = {p.c_tL, p.c_tR};
  for (int w = 0; w < 2; ++w) {
    const int row = half_car::kFtL + w;
    ss.C(row, 2 + w) = -kt[w];
    ss.C(row, 6 + w) = -ct[w];
    ss.D.row(row) = -ct[w] * m.E.row(2 + w);
    ss.D(row, w) += kt[w];
    ss.D1(row, w) = ct[w];
  }
}

// Names are rebuilt only when the layout changes.
void set_names(StateSpace& ss, const std::vector<PipelineTerms>& terms) {
  auto state_name = [](std::size_t X, Eigen::Index i) {
    return "eta_" + pipeline_label(X).substr(9) + std::to_string(i + 1);
  };
  std::size_t expected = 8;
  for (const auto& t : terms) expected += static_cast<std::size_t>(t.real.states());
  bool same = ss.state_names.size() == expected && ss.input_names.size() == 3 &&
              ss.output_names.size() == 9;
  std::size_t at = 8;
  for (std::size_t X = 0; X < terms.size() && same; ++X) {
    const Eigen::Index r = terms[X].real.states();
    at += static_cast<std::size_t>(r);
    if (r > 0) same = ss.state_names[at - 1] == state_name(X, r - 1);
  }
  if (same) return;
  ss.state_names.clear();
  for (const auto name : half_car::kMechanicalStateNames) ss.state_names.emplace_back(name);
  for (std::size_t X = 0; X < terms.size(); ++X) {
    for (Eigen::Index i = 0; i < terms[X].real.states(); ++i) {
      ss.state_names.push_back(state_name(X, i));
    }
  }
  ss.input_names.assign(half_car::kInputNames.begin(), half_car::kInputNames.end());
  ss.output_names.assign(half_car::kOutputNames.begin(), half_car::kOutputNames.end());
}

}  // namespace

void half_car_port_state_space(const VehicleParameters& p,
                               const std::vector<PortOperator>& pipelines, StateSpace& ss) {
  p.validate();
  for (const double mass : {p.m_s, p.I_r, p.m_uL, p.m_uR}) {
    if (!(mass > 0.0)) throw ModelError("half-car: masses and inertia must be positive");
  }
  for (std::size_t X = 0; X < pipelines.size(); ++X) {
    validate_port_operator(pipelines[X], pipeline_label(X));
  }
  check_chamber_coverage(pipelines);
  const HisGeometry g = his_geometry(p);
  std::vector<PipelineTerms> terms(pipelines.size());
  Eigen::Index n = 8;
  for (std::size_t X = 0; X < pipelines.size(); ++X) {
    PipelineTerms& t = terms[X];
    split_port_operator(pipelines[X], pipeline_label(X), t.split);
    realise_port_remainder(t.split, t.real);
    t.Ae = port_area_map(pipelines[X], g);
    t.U = g.T.transpose() * t.Ae;
    n += t.real.states();
  }
  const Mechanics m = assemble_mechanics(p, g, terms);
  ss.A.setZero(n, n);
  ss.B.setZero(n, 3);
  ss.C.resize(9, n);
  ss.D.resize(9, 3);
  ss.D1.resize(9, 3);
  fill_state_equation(m, terms, ss);
  fill_outputs(p, g, m, terms, ss);
  set_names(ss, terms);
  validate_state_space(ss);
}

StateSpace half_car_port_state_space(const VehicleParameters& p,
                                     const std::vector<PortOperator>& pipelines) {
  StateSpace ss;
  half_car_port_state_space(p, pipelines, ss);
  return ss;
}

}  // namespace hisnet::runtime
