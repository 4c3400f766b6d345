#include "tests/support/laplace_half_car.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace hisnet::testing {
namespace {

using cd = std::complex<double>;
using runtime::Chamber;

constexpr double kPi = 3.14159265358979323846;

int strut_of(Chamber c) { return c == Chamber::LeftUpper || c == Chamber::LeftLower ? 0 : 1; }

// Flow out of the chamber per unit strut compression rate: the lower chamber pushes out A_l,
// the upper (annulus) takes in A_u (docs/MODEL.md §3.1).
double area_sign(const runtime::VehicleParameters& p, Chamber c) {
  const double lower = kPi * p.D_b * p.D_b / 4.0;
  const double upper = kPi * (p.D_b * p.D_b - p.D_r * p.D_r) / 4.0;
  return c == Chamber::LeftUpper || c == Chamber::RightUpper ? -upper : lower;
}

cd admittance(const LaplaceElement& e, cd s) {
  switch (e.kind) {
    case LaplaceKind::R:
      return 1.0 / e.value;
    case LaplaceKind::I:
      return 1.0 / (e.value * s);
    case LaplaceKind::C:
      return e.value * s;
  }
  throw std::logic_error("laplace: unknown element kind");
}

Eigen::MatrixXcd nodal_admittance(const LaplaceNetlist& net, cd s) {
  const int N = net.node_count();
  Eigen::MatrixXcd Y = Eigen::MatrixXcd::Zero(N, N);
  for (const LaplaceElement& e : net.elements) {
    const cd y = admittance(e, s);
    if (e.a > 0) Y(e.a - 1, e.a - 1) += y;
    if (e.b > 0) Y(e.b - 1, e.b - 1) += y;
    if (e.a > 0 && e.b > 0) {
      Y(e.a - 1, e.b - 1) -= y;
      Y(e.b - 1, e.a - 1) -= y;
    }
  }
  return Y;
}

// Solves A x = rhs after Ruiz equilibration (rows and columns scaled by powers of two until
// every row and column has max-norm ~1): the mechanical (~1e5 N/m) and hydraulic (~1e-9 m^3/(Pa s))
// blocks differ by 14 orders, which an unscaled LU would turn into relative errors of 1e-2.
Eigen::MatrixXcd equilibrated_solve(Eigen::MatrixXcd A, const Eigen::MatrixXcd& rhs) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd row = Eigen::VectorXd::Ones(n), col = Eigen::VectorXd::Ones(n);
  for (int pass = 0; pass < 20; ++pass) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double f = std::exp2(-std::round(std::log2(A.row(i).cwiseAbs().maxCoeff()) / 2));
      A.row(i) *= f;
      row(i) *= f;
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      const double f = std::exp2(-std::round(std::log2(A.col(j).cwiseAbs().maxCoeff()) / 2));
      A.col(j) *= f;
      col(j) *= f;
    }
  }
  const Eigen::MatrixXcd y = A.fullPivLu().solve(row.asDiagonal() * rhs);
  return col.asDiagonal() * y;
}

}  // namespace

int LaplaceNetlist::node_count() const {
  int n = 0;
  for (const auto& e : elements) n = std::max({n, e.a, e.b});
  for (const auto& port : ports) n = std::max(n, port.node);
  return n;
}

Eigen::MatrixXcd laplace_port_impedance(const LaplaceNetlist& net, cd s) {
  const int N = net.node_count(), k = static_cast<int>(net.ports.size());
  Eigen::MatrixXcd S = Eigen::MatrixXcd::Zero(N, k);
  for (int j = 0; j < k; ++j) S(net.ports[static_cast<std::size_t>(j)].node - 1, j) = 1.0;
  const Eigen::MatrixXcd V = equilibrated_solve(nodal_admittance(net, s), S);
  return S.transpose() * V;
}

Eigen::MatrixXcd laplace_half_car_response(const runtime::VehicleParameters& p,
                                           const LaplaceNetlist& net, cd s) {
  const int N = net.node_count(), n = 4 + N;
  // Delta_i = T_i q: Delta_L = z_uL - z_s - l_L theta, Delta_R = z_uR - z_s + l_R theta.
  Eigen::Matrix<double, 2, 4> T;
  T << -1.0, -p.l_L, 1.0, 0.0, -1.0, p.l_R, 0.0, 1.0;
  const double ks[2] = {p.k_L, p.k_R};
  const cd kt[2] = {p.k_tL + p.c_tL * s, p.k_tR + p.c_tR * s};
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n);
  const double mass[4] = {p.m_s, p.I_r, p.m_uL, p.m_uR};
  for (int i = 0; i < 4; ++i) A(i, i) += mass[i] * s * s;
  for (int st = 0; st < 2; ++st) {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) A(i, j) += T(st, i) * ks[st] * T(st, j);
    }
  }
  A(2, 2) += kt[0];
  A(3, 3) += kt[1];
  A.bottomRightCorner(N, N) = nodal_admittance(net, s);
  for (const LaplacePort& port : net.ports) {
    const int st = strut_of(port.chamber), node = 4 + port.node - 1;
    const double e = area_sign(p, port.chamber);
    for (int i = 0; i < 4; ++i) {
      A(i, node) += T(st, i) * e;      // T^T F_h, F_h,st += e V_node
      A(node, i) -= e * s * T(st, i);  // Y V - J = 0, J = e s Delta_st
    }
  }
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, 3);
  rhs(2, 0) = kt[0];
  rhs(3, 1) = kt[1];
  rhs(1, 2) = 1.0;
  const Eigen::MatrixXcd x = equilibrated_solve(A, rhs);
  Eigen::MatrixXcd H = Eigen::MatrixXcd::Zero(9, 3);
  H.row(0) = x.row(0);
  H.row(1) = x.row(1);
  H.row(2) = s * s * x.row(0);
  for (int st = 0; st < 2; ++st) {
    Eigen::RowVectorXcd delta = Eigen::RowVectorXcd::Zero(3);
    for (int i = 0; i < 4; ++i) delta += T(st, i) * x.row(i);
    H.row(3 + st) = delta;
    H.row(5 + st) = ks[st] * delta;
  }
  for (const LaplacePort& port : net.ports) {
    H.row(5 + strut_of(port.chamber)) += area_sign(p, port.chamber) * x.row(4 + port.node - 1);
  }
  for (int w = 0; w < 2; ++w) {
    Eigen::RowVectorXcd road = Eigen::RowVectorXcd::Zero(3);
    road(w) = 1.0;
    H.row(7 + w) = kt[w] * (road - x.row(2 + w));
  }
  return H;
}

LaplaceNetlist laplace_benchmark_his(const runtime::VehicleParameters& p) {
  using K = LaplaceKind;
  LaplaceNetlist net;
  net.elements = {{K::R, 1, 3, p.R_u}, {K::R, 2, 3, p.R_l}, {K::R, 3, 4, p.R_a},
                  {K::C, 4, 0, p.C_A}, {K::R, 5, 7, p.R_l}, {K::R, 6, 7, p.R_u},
                  {K::R, 7, 8, p.R_a}, {K::C, 8, 0, p.C_A}};
  net.ports = {{1, Chamber::LeftUpper},
               {2, Chamber::RightLower},
               {5, Chamber::LeftLower},
               {6, Chamber::RightUpper}};
  return net;
}

LaplaceNetlist random_laplace_network(std::mt19937_64& rng, int nodes, int extra_elements,
                                      int ports) {
  if (ports < 1 || ports > 4 || nodes < ports) {
    throw std::invalid_argument("random_laplace_network: need 1..4 ports and nodes >= ports");
  }
  std::uniform_int_distribution<int> kind(0, 2);
  std::uniform_real_distribution<double> spread(-2.0, 2.0);
  auto element = [&](int a, int b) {
    const auto k = static_cast<LaplaceKind>(kind(rng));
    const double base = k == LaplaceKind::R ? 1e9 : k == LaplaceKind::I ? 1e7 : 1e-10;
    return LaplaceElement{k, a, b, base * std::pow(10.0, spread(rng))};
  };
  LaplaceNetlist net;
  for (int node = 1; node <= nodes; ++node) {  // a random spanning tree over 0..nodes
    net.elements.push_back(element(std::uniform_int_distribution<int>(0, node - 1)(rng), node));
  }
  std::uniform_int_distribution<int> any(0, nodes);
  for (int e = 0; e < extra_elements; ++e) {
    const int a = any(rng);
    int b = any(rng);
    while (b == a) b = any(rng);
    net.elements.push_back(element(a, b));
  }
  constexpr Chamber order[4] = {Chamber::LeftUpper, Chamber::LeftLower, Chamber::RightUpper,
                                Chamber::RightLower};
  for (int j = 0; j < ports; ++j) net.ports.push_back({j + 1, order[j]});
  return net;
}

}  // namespace hisnet::testing
