#include "runtime/vehicle/full_car_port_model.h"

#include <cstddef>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/vehicle/half_car_layout.h"
#include "runtime/vehicle/port_geometry.h"
#include "runtime/vehicle/port_realisation.h"
#include "runtime/vehicle/port_split.h"

namespace hisnet::runtime {
namespace {

constexpr int kDof = 7;     // z_s, theta, phi, four wheels
constexpr int kStruts = 4;  // FL, FR, RL, RR
constexpr int kInputs = 6;
constexpr int kOutputs = 16;

using Matrix47 = Eigen::Matrix<double, kStruts, kDof>;
using Matrix7 = Eigen::Matrix<double, kDof, kDof>;
using Matrix76 = Eigen::Matrix<double, kDof, kInputs>;

// The corner geometry and the springs and tyres (docs/MODEL.md §2.1).
struct Geometry {
  Matrix47 T;                     // Delta = T q
  Eigen::Vector4d k_s, k_t, c_t;  // per corner
  double A_u = 0.0, A_l = 0.0;
};

Geometry geometry_of(const FullCarParameters& p) {
  Geometry g;
  const double y[kStruts] = {p.l_f, -p.l_f, p.l_r, -p.l_r};
  const double x[kStruts] = {p.a, p.a, -p.b, -p.b};
  g.T.setZero();
  for (int i = 0; i < kStruts; ++i) {
    g.T(i, 0) = -1.0;
    g.T(i, 1) = -y[i];
    g.T(i, 2) = -x[i];
    g.T(i, 3 + i) = 1.0;
  }
  g.k_s << p.k_f, p.k_f, p.k_r, p.k_r;
  g.k_t << p.k_tf, p.k_tf, p.k_tr, p.k_tr;
  g.c_t << p.c_tf, p.c_tf, p.c_tr, p.c_tr;
  g.A_u = p.upper_area();
  g.A_l = p.lower_area();
  return g;
}

PortMatrixView view(const FullCarPipeline& h) { return {h.ports(), h.den, h.num}; }

// A_e (4 x k): port j's flow out of its chamber is A_e(:, j)^T v.
Eigen::MatrixXd area_map(const FullCarPipeline& h, const Geometry& g) {
  Eigen::MatrixXd Ae = Eigen::MatrixXd::Zero(kStruts, h.ports());
  for (int j = 0; j < h.ports(); ++j) {
    const CornerChamber& c = h.chambers[static_cast<std::size_t>(j)];
    Ae(c.corner, j) = c.upper ? -g.A_u : g.A_l;
  }
  return Ae;
}

void check_pipelines(const std::vector<FullCarPipeline>& pipelines) {
  for (std::size_t X = 0; X < pipelines.size(); ++X) {
    const FullCarPipeline& h = pipelines[X];
    for (const CornerChamber& c : h.chambers) {
      if (c.corner < full_car::kFL || c.corner > full_car::kRR) {
        throw ModelError("full car: " + pipeline_label(X) + " names corner " +
                         std::to_string(static_cast<int>(c.corner)) + " (allowed: 0 to 3)");
      }
    }
    validate_port_matrix(view(h), pipeline_label(X));
  }
  for (int corner = 0; corner < kStruts; ++corner) {
    for (const bool upper : {true, false}) {
      const CornerChamber c{static_cast<full_car::Corner>(corner), upper};
      std::size_t owner = pipelines.size();
      for (std::size_t X = 0; X < pipelines.size(); ++X) {
        for (const CornerChamber& port : pipelines[X].chambers) {
          if (!(port == c)) continue;
          if (owner != pipelines.size()) {
            const std::string where =
                owner == X ? "twice in " + pipeline_label(X)
                           : "in both " + pipeline_label(owner) + " and " + pipeline_label(X);
            throw ModelError("full car: chamber " + chamber_name(c) + " is a port " + where +
                             " (each chamber is the port of one pipeline)");
          }
          owner = X;
        }
      }
      if (owner == pipelines.size()) {
        throw ModelError("full car: chamber " + chamber_name(c) +
                         " is the port of no pipeline (a sealed chamber locks its strut under "
                         "incompressible fluid)");
      }
    }
  }
}

struct PipelineTerms {
  PortSplit split;
  PortRealisation real;
  Eigen::MatrixXd Ae, U;  // 4 x k, 7 x k
  double d = 1.0;
};

// M q'' + Cd q' + K q = Kr u + Cr u' - sum_X U_X p_sp,X.
struct Mechanics {
  Matrix7 M, Cd, K, Minv;
  Matrix76 Kr, Cr, E;  // E = M^-1 Cr: v = q' - E u
};

Mechanics assemble(const FullCarParameters& p, const Geometry& g,
                   const std::vector<PipelineTerms>& terms) {
  Mechanics m;
  Eigen::Matrix<double, kDof, 1> masses;
  masses << p.m_s, p.I_x, p.I_y, p.m_uf, p.m_uf, p.m_ur, p.m_ur;
  m.M = masses.asDiagonal();
  m.K = g.T.transpose() * g.k_s.asDiagonal() * g.T;
  m.Cd.setZero();
  m.Kr.setZero();
  m.Cr.setZero();
  for (int i = 0; i < kStruts; ++i) {
    m.K(3 + i, 3 + i) += g.k_t(i);
    m.Cd(3 + i, 3 + i) += g.c_t(i);
    m.Kr(3 + i, i) = g.k_t(i);
    m.Cr(3 + i, i) = g.c_t(i);
  }
  m.Kr(1, full_car::kMx) = 1.0;  // e_theta M_x
  m.Kr(2, full_car::kMy) = 1.0;  // e_phi M_y
  for (const PipelineTerms& t : terms) {
    m.M.noalias() += t.U * t.split.M2 * t.U.transpose();
    m.Cd.noalias() += t.U * t.split.M1 * t.U.transpose();
    m.K.noalias() += t.U * t.split.M0 * t.U.transpose();
  }
  const Eigen::LLT<Matrix7> llt(m.M);
  if (llt.info() != Eigen::Success) {
    const double lowest = Eigen::SelfAdjointEigenSolver<Matrix7>(m.M).eigenvalues()(0);
    throw ModelError(
        "full car: the s^2 terms of the port operators make the mass matrix not positive "
        "definite (smallest eigenvalue " +
        format_number(lowest) + ")");
  }
  m.Minv = llt.solve(Matrix7::Identity());
  m.E = m.Minv * m.Cr;
  return m;
}

}  // namespace

std::string chamber_name(const CornerChamber& c) {
  const auto corner = static_cast<std::size_t>(c.corner);
  const std::string where =
      corner < full_car::kCornerNames.size() ? std::string(full_car::kCornerNames[corner]) : "?";
  return where + (c.upper ? " upper" : " lower");
}

FullCarPipeline star_pipeline(const std::vector<CornerChamber>& chambers,
                              const std::vector<double>& valves, const BranchOperator& G) {
  if (valves.size() != chambers.size()) {
    throw ModelError("star pipeline: " + std::to_string(valves.size()) + " valves for " +
                     std::to_string(chambers.size()) + " chambers (one each)");
  }
  validate_branch(G, "star pipeline branch");
  const std::size_t k = chambers.size();
  FullCarPipeline h;
  h.chambers = chambers;
  h.den = G.Q;
  h.num.assign(k * k, G.P);
  for (std::size_t i = 0; i < k; ++i) {
    Polynomial sRQ(G.Q.size() + 1, 0.0);  // R_i s Q
    for (std::size_t m = 0; m < G.Q.size(); ++m) sRQ[m + 1] = valves[i] * G.Q[m];
    h.num[i * k + i] = add(G.P, sRQ);
  }
  return h;
}

std::vector<FullCarPipeline> cross_axle_pipelines(double R_u, double R_l, const BranchOperator& G) {
  using namespace full_car;
  return {star_pipeline({{kFL, true}, {kRL, true}, {kFR, false}, {kRR, false}},
                        {R_u, R_u, R_l, R_l}, G),
          star_pipeline({{kFL, false}, {kRL, false}, {kFR, true}, {kRR, true}},
                        {R_l, R_l, R_u, R_u}, G)};
}

std::vector<FullCarPipeline> per_axle_pipelines(double R_u, double R_l, const BranchOperator& G) {
  using namespace full_car;
  return {star_pipeline({{kFL, true}, {kFR, false}}, {R_u, R_l}, G),
          star_pipeline({{kFL, false}, {kFR, true}}, {R_l, R_u}, G),
          star_pipeline({{kRL, true}, {kRR, false}}, {R_u, R_l}, G),
          star_pipeline({{kRL, false}, {kRR, true}}, {R_l, R_u}, G)};
}

StateSpace full_car_port_state_space(const FullCarParameters& p,
                                     const std::vector<FullCarPipeline>& pipelines) {
  p.validate();
  check_pipelines(pipelines);
  const Geometry g = geometry_of(p);
  std::vector<PipelineTerms> terms(pipelines.size());
  Eigen::Index n = 2 * kDof;
  for (std::size_t X = 0; X < pipelines.size(); ++X) {
    PipelineTerms& t = terms[X];
    split_port_matrix(view(pipelines[X]), pipeline_label(X), t.split);
    realise_port_remainder(t.split, t.real);
    t.Ae = area_map(pipelines[X], g);
    t.U = g.T.transpose() * t.Ae;
    n += t.real.states();
  }
  const Mechanics m = assemble(p, g, terms);

  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.B = Eigen::MatrixXd::Zero(n, kInputs);
  // q' = v + E u; M v' = -K q - Cd v + (Kr - Cd E) u - sum U C d eta~;
  // eta~' = A_r eta~ + (B_r / d) U^T q.
  ss.A.block<kDof, kDof>(0, kDof).setIdentity();
  ss.A.block<kDof, kDof>(kDof, 0).noalias() = -m.Minv * m.K;
  ss.A.block<kDof, kDof>(kDof, kDof).noalias() = -m.Minv * m.Cd;
  ss.B.topRows<kDof>() = m.E;
  ss.B.middleRows<kDof>(kDof).noalias() = m.Minv * (m.Kr - m.Cd * m.E);
  Eigen::Index offset = 2 * kDof;
  for (PipelineTerms& t : terms) {
    const Eigen::Index r = t.real.states();
    if (r == 0) continue;
    const Eigen::MatrixXd to_velocity = -m.Minv * t.U * t.real.C;
    const Eigen::MatrixXd from_position = t.real.B * t.U.transpose();
    t.d = half_car_layout::balancing_factor(to_velocity.norm(), from_position.norm());
    ss.A.block(kDof, offset, kDof, r) = t.d * to_velocity;
    ss.A.block(offset, 0, r, kDof) = from_position / t.d;
    ss.A.block(offset, offset, r, r) = t.real.A;
    offset += r;
  }

  // Outputs: z_s, theta, phi; zdd_s = v_0' + E_0 u'; Delta = T q; F = K_s Delta + sum A_e (M2
  // U^T q'' + M1 U^T q' + M0 U^T q + C d eta~); F_t = k_t (z_r - z_u) + c_t (z_r' - z_u'), with
  // q' = v + E u and q'' = v' + E u'.
  using namespace full_car;
  ss.C = Eigen::MatrixXd::Zero(kOutputs, n);
  ss.D = Eigen::MatrixXd::Zero(kOutputs, kInputs);
  ss.D1 = Eigen::MatrixXd::Zero(kOutputs, kInputs);
  ss.C(kZs, 0) = 1.0;
  ss.C(kTheta, 1) = 1.0;
  ss.C(kPhi, 2) = 1.0;
  ss.C.row(kZddS) = ss.A.row(kDof);
  ss.D.row(kZddS) = ss.B.row(kDof);
  ss.D1.row(kZddS) = m.E.row(0);
  ss.C.block<kStruts, kDof>(kDeltaFL, 0) = g.T;
  Matrix47 L0 = g.k_s.asDiagonal() * g.T, L1 = Matrix47::Zero(), L2 = Matrix47::Zero();
  offset = 2 * kDof;
  for (const PipelineTerms& t : terms) {
    L0.noalias() += t.Ae * t.split.M0 * t.U.transpose();
    L1.noalias() += t.Ae * t.split.M1 * t.U.transpose();
    L2.noalias() += t.Ae * t.split.M2 * t.U.transpose();
    const Eigen::Index r = t.real.states();
    if (r > 0) ss.C.block(kFFL, offset, kStruts, r).noalias() = t.d * (t.Ae * t.real.C);
    offset += r;
  }
  auto forces = ss.C.middleRows<kStruts>(kFFL);
  forces.leftCols<kDof>() += L0;
  forces.middleCols<kDof>(kDof) += L1;
  forces.noalias() += L2 * ss.A.middleRows<kDof>(kDof);
  ss.D.middleRows<kStruts>(kFFL).noalias() = L2 * ss.B.middleRows<kDof>(kDof) + L1 * m.E;
  ss.D1.middleRows<kStruts>(kFFL).noalias() = L2 * m.E;
  for (int i = 0; i < kStruts; ++i) {
    const int row = kFtFL + i;
    ss.C(row, 3 + i) = -g.k_t(i);
    ss.C(row, kDof + 3 + i) = -g.c_t(i);
    ss.D.row(row) = -g.c_t(i) * m.E.row(3 + i);
    ss.D(row, i) += g.k_t(i);
    ss.D1(row, i) = g.c_t(i);
  }

  for (const auto name : kMechanicalStateNames) ss.state_names.emplace_back(name);
  for (std::size_t X = 0; X < terms.size(); ++X) {
    for (Eigen::Index i = 0; i < terms[X].real.states(); ++i) {
      ss.state_names.push_back("eta_" + pipeline_label(X).substr(9) + std::to_string(i + 1));
    }
  }
  ss.input_names.assign(kInputNames.begin(), kInputNames.end());
  ss.output_names.assign(kOutputNames.begin(), kOutputNames.end());
  validate_state_space(ss);
  return ss;
}

Eigen::MatrixXcd full_car_port_frequency_response(const FullCarParameters& p,
                                                  const std::vector<FullCarPipeline>& pipelines,
                                                  std::complex<double> s) {
  using Complex = std::complex<double>;
  p.validate();
  check_pipelines(pipelines);
  const Geometry g = geometry_of(p);
  const Eigen::Matrix<Complex, kStruts, kDof> T = g.T.cast<Complex>();
  // Dynamic stiffness of the struts: K_s T + sum_X A_e,X H_X(s) A_e,X^T T (4 x 7).
  Eigen::Matrix<Complex, kStruts, kDof> strut = g.k_s.cast<Complex>().asDiagonal() * T;
  for (const FullCarPipeline& h : pipelines) {
    const Eigen::MatrixXcd Ae = area_map(h, g).cast<Complex>();
    strut += Ae * evaluate_port_matrix(view(h), s) * Ae.transpose() * T;
  }
  Eigen::Matrix<Complex, kDof, kDof> Z = T.transpose() * strut;
  Eigen::Matrix<Complex, kDof, 1> masses;
  masses << p.m_s, p.I_x, p.I_y, p.m_uf, p.m_uf, p.m_ur, p.m_ur;
  Z.diagonal() += s * s * masses;
  Eigen::Matrix<Complex, kDof, kInputs> rhs = Eigen::Matrix<Complex, kDof, kInputs>::Zero();
  Eigen::Vector4cd kt;
  for (int i = 0; i < kStruts; ++i) {
    kt(i) = g.k_t(i) + g.c_t(i) * s;
    Z(3 + i, 3 + i) += kt(i);
    rhs(3 + i, i) = kt(i);
  }
  rhs(1, full_car::kMx) = 1.0;
  rhs(2, full_car::kMy) = 1.0;
  const Eigen::Matrix<Complex, kDof, kInputs> q = Z.partialPivLu().solve(rhs);
  using namespace full_car;
  Eigen::MatrixXcd H(kOutputs, kInputs);
  H.row(kZs) = q.row(0);
  H.row(kTheta) = q.row(1);
  H.row(kPhi) = q.row(2);
  H.row(kZddS) = s * s * q.row(0);
  H.middleRows<kStruts>(kDeltaFL) = T * q;
  H.middleRows<kStruts>(kFFL) = strut * q;
  for (int i = 0; i < kStruts; ++i) {
    Eigen::Matrix<Complex, 1, kInputs> road = Eigen::Matrix<Complex, 1, kInputs>::Zero();
    road(i) = 1.0;
    H.row(kFtFL + i) = kt(i) * (road - q.row(3 + i));
  }
  return H;
}

}  // namespace hisnet::runtime
