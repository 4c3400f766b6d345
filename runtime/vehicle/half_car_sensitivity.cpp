// The half-car state space and its parameter derivatives (half_car_sensitivity.h,
// docs/MODEL.md §10.1).
#include "runtime/vehicle/half_car_sensitivity.h"

#include <cmath>
#include <string>

#include "generated/half_car_state_space.h"
#include "runtime/errors.h"
#include "runtime/vehicle/half_car_layout.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

using namespace half_car_layout;  // NOLINT: the generated layout's offsets

template <int R, int C>
using RowMajor = Eigen::Matrix<double, R, C, Eigen::RowMajor>;

double coefficient(const Polynomial& p, int k) {
  return k < static_cast<int>(p.size()) ? p[static_cast<std::size_t>(k)] : 0.0;
}

// The split of G and its tangent along one derivative: the long division of branch_operator.cpp
// run on (value, tangent) pairs.
struct SplitTangent {
  double g[3] = {0.0, 0.0, 0.0};
  Eigen::VectorXd remainder;  // deg Q entries
  Eigen::VectorXd denominator;
};

SplitTangent split_tangent(const BranchOperator& g, const BranchOperatorDerivative& dg) {
  const int n = static_cast<int>(g.Q.size()) - 1;
  const int dp = degree(g.P);
  std::vector<double> work(static_cast<std::size_t>(n + 3), 0.0), dwork(work.size(), 0.0);
  for (int k = 0; k <= dp; ++k) {
    work[static_cast<std::size_t>(k)] = g.P[static_cast<std::size_t>(k)];
    dwork[static_cast<std::size_t>(k)] = coefficient(dg.P, k);
  }
  SplitTangent t;
  const double lead = g.Q[static_cast<std::size_t>(n)], dlead = coefficient(dg.Q, n);
  for (int k = dp - n; k >= 0; --k) {
    const auto kn = static_cast<std::size_t>(k + n);
    const double q = work[kn] / lead;
    const double dq = (dwork[kn] - q * dlead) / lead;
    t.g[k] = dq;
    for (int j = 0; j <= n; ++j) {
      const auto kj = static_cast<std::size_t>(k + j);
      work[kj] -= q * g.Q[static_cast<std::size_t>(j)];
      dwork[kj] -= dq * g.Q[static_cast<std::size_t>(j)] + q * coefficient(dg.Q, j);
    }
  }
  t.remainder.resize(n);
  t.denominator.resize(n + 1);
  for (int k = 0; k < n; ++k) t.remainder(k) = dwork[static_cast<std::size_t>(k)];
  for (int k = 0; k <= n; ++k) t.denominator(k) = coefficient(dg.Q, k);
  return t;
}

// Observable companion realisation of r/Q in sigma = s / w0 (w0 frozen), back in s:
// A = w0 Ao(alpha), B = w0 beta, C = e_n^T, alpha_k = q_k / (q_n w0^(n-k)), beta_k likewise.
struct Companion {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
};

double frequency_scale(const Eigen::VectorXd& q) {
  const Eigen::Index n = q.size() - 1;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (q(k) != 0.0) return std::pow(std::abs(q(k) / q(n)), 1.0 / double(n - k));
  }
  return 1.0;
}

// The realisation at (r, q) when dr, dq are zero; its tangent (C fixed) otherwise.
Companion companion(const Eigen::VectorXd& r, const Eigen::VectorXd& q, const Eigen::VectorXd& dr,
                    const Eigen::VectorXd& dq, double w0, bool tangent) {
  const Eigen::Index n = q.size() - 1;
  Companion c;
  c.A = Eigen::MatrixXd::Zero(n, n);
  c.B = Eigen::VectorXd::Zero(n);
  c.C = Eigen::RowVectorXd::Zero(n);
  const double qn = q(n), dqn = tangent ? dq(n) : 0.0;
  double scale = 1.0 / qn;  // 1 / (q_n w0^(n-k))
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    scale /= w0;
    const double alpha = q(k) * scale, beta = (k < r.size() ? r(k) : 0.0) * scale;
    if (tangent) {
      c.A(k, n - 1) = -w0 * (dq(k) * scale - alpha * dqn / qn);
      c.B(k) = w0 * ((k < dr.size() ? dr(k) : 0.0) * scale - beta * dqn / qn);
    } else {
      c.A(k, n - 1) = -w0 * alpha;
      c.B(k) = w0 * beta;
    }
  }
  if (!tangent) {
    for (Eigen::Index i = 1; i < n; ++i) c.A(i, i - 1) = w0;
    c.C(n - 1) = 1.0;
  }
  return c;
}

void evaluate_mechanical(const double* in, bool with_inertance, double* out, double* jacobian) {
  if (with_inertance) {
    hisnet_half_car_state_space_mechanical(in, out);
    hisnet_half_car_state_space_mechanical_jacobian(in, jacobian);
  } else {
    hisnet_half_car_state_space_mechanical_without_inertance(in, out);
    hisnet_half_car_state_space_mechanical_without_inertance_jacobian(in, jacobian);
  }
}

}  // namespace

void half_car_state_space_with_derivatives(const VehicleParameters& p,
                                           const BranchOperator& branch_A,
                                           const std::vector<BranchOperatorDerivative>& d_A,
                                           const BranchOperator& branch_B,
                                           const std::vector<BranchOperatorDerivative>& d_B,
                                           StateSpace& ss, std::vector<StateSpaceDerivative>& dss) {
  if (d_A.size() != d_B.size()) {
    throw ModelError("half-car derivatives: " + std::to_string(d_A.size()) +
                     " parameters for branch A but " + std::to_string(d_B.size()) +
                     " for branch B");
  }
  // The nominal model as half_car_state_space builds it: validation, the mass-matrix check and
  // the names; its mechanical part is reused, its branch realisation replaced.
  half_car_state_space(p, branch_A, branch_B, ss);
  const BranchOperator* branch[2] = {&branch_A, &branch_B};
  const std::vector<BranchOperatorDerivative>* deriv[2] = {&d_A, &d_B};
  const BranchSplit splits[2] = {split_branch(branch_A, "branch A"),
                                 split_branch(branch_B, "branch B")};
  const std::size_t np = d_A.size();
  std::vector<SplitTangent> tangents[2];
  bool inertance = splits[0].g2 != 0.0 || splits[1].g2 != 0.0;
  for (int X = 0; X < 2; ++X) {
    for (std::size_t k = 0; k < np; ++k) {
      tangents[X].push_back(split_tangent(*branch[X], (*deriv[X])[k]));
      inertance = inertance || tangents[X].back().g[2] != 0.0;
    }
  }
  const std::array<double, kInputs> inputs = mechanical_inputs(p, splits);
  const double* in = inputs.data();
  double mech[kOutputs];
  double jac[kOutputs * 6];  // d mech_i / d (A_g0, A_g1, A_g2, B_g0, B_g1, B_g2)
  // The form without inertance is exact only at g2 = 0: its g2 derivative needs the full one.
  evaluate_mechanical(in, inertance, mech, jac);

  Companion real[2];
  double w0[2] = {1.0, 1.0}, d[2] = {1.0, 1.0};
  Eigen::Index nb[2];
  for (int X = 0; X < 2; ++X) {
    const Eigen::VectorXd r = splits[X].remainder, q = splits[X].denominator;
    nb[X] = q.size() - 1;
    if (nb[X] == 0) continue;
    w0[X] = frequency_scale(q);
    real[X] = companion(r, q, r, q, w0[X], false);
    const Eigen::Map<const Eigen::Vector4d> xi(mech + kOffXi + 4 * X);
    const Eigen::Map<const Eigen::Vector4d> coupling(mech + kOffCoupling + 4 * X);
    d[X] = balancing_factor(coupling.norm() * real[X].C.norm(), real[X].B.norm() * xi.norm());
  }
  const Eigen::Index n = 8 + nb[0] + nb[1];
  ss.A.setZero(n, n);
  ss.B.conservativeResize(n, 3);
  ss.B.bottomRows(n - 8).setZero();
  ss.C.conservativeResize(9, n);
  ss.C.rightCols(n - 8).setZero();
  ss.A.topLeftCorner<8, 8>() = Eigen::Map<const RowMajor<8, 8>>(mech + kOffA);
  // The realisation's state names: eta_A1.. then eta_B1.. as half_car_state_space's.
  ss.state_names.resize(8);
  for (int X = 0; X < 2; ++X) {
    for (Eigen::Index i = 0; i < nb[X]; ++i) {
      ss.state_names.push_back(std::string(X == 0 ? "eta_A" : "eta_B") + std::to_string(i + 1));
    }
  }

  Eigen::Index offset = 8;
  for (int X = 0; X < 2; ++X) {
    if (nb[X] == 0) continue;
    const Eigen::Map<const Eigen::Vector4d> xi(mech + kOffXi + 4 * X);
    const Eigen::Map<const Eigen::Vector4d> coupling(mech + kOffCoupling + 4 * X);
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> output(mech + kOffOutput + 9 * X);
    const Companion& r = real[X];
    ss.A.block(4, offset, 4, nb[X]).noalias() = (d[X] * coupling) * r.C;
    ss.A.block(offset, 0, nb[X], 4).noalias() = (r.B / d[X]) * xi.transpose();
    ss.A.block(offset, offset, nb[X], nb[X]) = r.A;
    ss.C.block(0, offset, 9, nb[X]).noalias() = (d[X] * output) * r.C;
    offset += nb[X];
  }

  dss.assign(np, StateSpaceDerivative{});
  for (std::size_t k = 0; k < np; ++k) {
    // d mech = J dg with dg = (A_g0, A_g1, A_g2, B_g0, B_g1, B_g2) of parameter k.
    double dg[6];
    for (int X = 0; X < 2; ++X) {
      for (int i = 0; i < 3; ++i) dg[3 * X + i] = tangents[X][k].g[i];
    }
    double dmech[kOutputs];
    for (int i = 0; i < kOutputs; ++i) {
      double sum = 0.0;
      for (int j = 0; j < 6; ++j) sum += jac[i * 6 + j] * dg[j];
      dmech[i] = sum;
    }
    StateSpaceDerivative& D = dss[k];
    D.A.setZero(n, n);
    D.B.setZero(n, 3);
    D.C.setZero(9, n);
    D.A.topLeftCorner<8, 8>() = Eigen::Map<const RowMajor<8, 8>>(dmech + kOffA);
    D.B.topRows<8>() = Eigen::Map<const RowMajor<8, 3>>(dmech + kOffB);
    D.C.leftCols<8>() = Eigen::Map<const RowMajor<9, 8>>(dmech + kOffC);
    D.D = Eigen::Map<const RowMajor<9, 3>>(dmech + kOffD);
    D.D1 = Eigen::Map<const RowMajor<9, 3>>(dmech + kOffD1);
    offset = 8;
    for (int X = 0; X < 2; ++X) {
      if (nb[X] == 0) continue;
      const Eigen::Map<const Eigen::Vector4d> xi(mech + kOffXi + 4 * X);
      const Eigen::Map<const Eigen::Vector4d> dxi(dmech + kOffXi + 4 * X);
      const Eigen::Map<const Eigen::Vector4d> dcoupling(dmech + kOffCoupling + 4 * X);
      const Eigen::Map<const Eigen::Matrix<double, 9, 1>> doutput(dmech + kOffOutput + 9 * X);
      const SplitTangent& t = tangents[X][k];
      const Companion dr = companion(splits[X].remainder, splits[X].denominator, t.remainder,
                                     t.denominator, w0[X], true);
      const Companion& r = real[X];
      D.A.block(4, offset, 4, nb[X]).noalias() = (d[X] * dcoupling) * r.C;
      D.A.block(offset, 0, nb[X], 4).noalias() =
          (dr.B / d[X]) * xi.transpose() + (r.B / d[X]) * dxi.transpose();
      D.A.block(offset, offset, nb[X], nb[X]) = dr.A;
      D.C.block(0, offset, 9, nb[X]).noalias() = (d[X] * doutput) * r.C;
      offset += nb[X];
    }
  }
  validate_state_space(ss);
  validate_state_space_derivatives(ss, dss);
}

}  // namespace hisnet::runtime
