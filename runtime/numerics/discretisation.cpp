#include "runtime/numerics/discretisation.h"

#include <cmath>
#include <vector>

#include <unsupported/Eigen/MatrixFunctions>

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::runtime {

int hold_coefficient_count(HoldOrder hold) { return hold == HoldOrder::kFirstOrder ? 2 : 4; }

Discretisation discretise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double step,
                          HoldOrder hold) {
  require_in_interval<OptionError>("simulation step h", step, {0.0, 1.0, true, false}, "s");
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n) throw ModelError("discretise: A and B shapes disagree");
  const int p = hold_coefficient_count(hold);
  // Unit-norm input columns inside the exponential; the chain blocks commute with the scaling.
  Eigen::VectorXd column_scale = Eigen::VectorXd::Ones(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double norm = B.col(j).norm() * step;
    if (norm > 0.0) column_scale(j) = std::exp2(std::round(std::log2(norm)));
  }
  const Eigen::Index size = n + p * m;
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(size, size);
  Z.topLeftCorner(n, n) = A * step;
  Z.block(0, n, n, m) = (B * step) * column_scale.cwiseInverse().asDiagonal();
  for (int j = 0; j + 1 < p; ++j) {
    Z.block(n + j * m, n + (j + 1) * m, m, m).setIdentity();
  }
  const Eigen::MatrixXd expZ = Z.exp();
  Discretisation d;
  d.step = step;
  d.hold = hold;
  d.Phi = expZ.topLeftCorner(n, n);
  double factorial = 1.0;
  for (int j = 0; j < p; ++j) {
    if (j > 0) factorial *= j;
    d.Gamma.push_back(factorial * expZ.block(0, n + j * m, n, m) * column_scale.asDiagonal());
  }
  return d;
}

Discretisation discretise(const StateSpace& ss, double step, HoldOrder hold,
                          const std::vector<Eigen::Index>& input_columns) {
  if (input_columns.empty()) return discretise(ss.A, ss.B, step, hold);
  Eigen::MatrixXd B(ss.num_states(), static_cast<Eigen::Index>(input_columns.size()));
  for (std::size_t j = 0; j < input_columns.size(); ++j) {
    const Eigen::Index col = input_columns[j];
    if (col < 0 || col >= ss.num_inputs())
      throw ModelError("discretise: input column out of range");
    B.col(static_cast<Eigen::Index>(j)) = ss.B.col(col);
  }
  return discretise(ss.A, B, step, hold);
}

void hold_coefficients(HoldOrder hold, double step, double u_k, double du_k_right, double u_next,
                       double du_next_left, double* c) {
  if (hold == HoldOrder::kFirstOrder) {
    c[0] = u_k;
    c[1] = u_next - u_k;
    return;
  }
  // Cubic Hermite in tau = (t - t_k)/h: u = c0 + c1 tau + c2 tau^2 + c3 tau^3.
  const double r0 = step * du_k_right, r1 = step * du_next_left;
  c[0] = u_k;
  c[1] = r0;
  c[2] = 3.0 * (u_next - u_k) - 2.0 * r0 - r1;
  c[3] = 2.0 * (u_k - u_next) + r0 + r1;
}

void constrain_hold_mean(HoldOrder hold, double step, double du_k_right, double u_next, double mean,
                         double* c) {
  if (hold == HoldOrder::kFirstOrder) return;
  // u = c0 + c1 tau + c2 tau^2 + c3 tau^3 with c0 = u_k, c1 = h u'(t_k+),
  // c0 + c1 + c2 + c3 = u_{k+1} and c0 + c1/2 + c2/3 + c3/4 = mean.
  const double c0 = c[0], c1 = step * du_k_right;
  const double P = u_next - c0 - c1, Q = mean - c0 - 0.5 * c1;
  c[1] = c1;
  c[2] = 12.0 * Q - 3.0 * P;
  c[3] = 4.0 * P - 12.0 * Q;
}

}  // namespace hisnet::runtime
