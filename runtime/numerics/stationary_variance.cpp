#include "runtime/numerics/stationary_variance.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <unsupported/Eigen/MatrixFunctions>

#include "runtime/errors.h"
#include "runtime/numerics/lyapunov.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {

namespace {

void check(const StateSpace& ss, Eigen::Index out, std::span<const Eigen::Index> inputs,
           const TrackFilter& f) {
  if (out < 0 || out >= ss.num_outputs()) {
    throw ModelError("stationary variance: output index " + std::to_string(out) +
                     " is out of range [0, " + std::to_string(ss.num_outputs()) + ")");
  }
  for (const Eigen::Index i : inputs) {
    if (i < 0 || i >= ss.num_inputs()) {
      throw ModelError("stationary variance: input index " + std::to_string(i) +
                       " is out of range [0, " + std::to_string(ss.num_inputs()) + ")");
    }
  }
  if (!(f.low_corner > 0) || !(f.high_corner > f.low_corner) || !(f.intensity > 0) ||
      !std::isfinite(f.high_corner) || !std::isfinite(f.intensity)) {
    throw ModelError(
        "stationary variance: the track filter needs 0 < a < b and W > 0 (finite); "
        "got a = " +
        format_number(f.low_corner) + ", b = " + format_number(f.high_corner) +
        ", W = " + format_number(f.intensity));
  }
}

// The model with one filter (z, q) per track appended: states [x; z_1, q_1; z_2, q_2; ...].
struct Augmented {
  Eigen::MatrixXd A;
  Eigen::RowVectorXd c;
  Eigen::MatrixXd noise;  // G W G^T
};

Augmented augment(const StateSpace& ss, Eigen::Index out, std::span<const Eigen::Index> inputs,
                  const TrackFilter& f) {
  const Eigen::Index n = ss.num_states();
  const Eigen::Index N = n + 2 * static_cast<Eigen::Index>(inputs.size());
  const double a = f.low_corner, b = f.high_corner;
  Augmented g{Eigen::MatrixXd::Zero(N, N), Eigen::RowVectorXd::Zero(N),
              Eigen::MatrixXd::Zero(N, N)};
  g.A.topLeftCorner(n, n) = ss.A;
  g.c.head(n) = ss.C.row(out);
  for (std::size_t t = 0; t < inputs.size(); ++t) {
    const Eigen::Index z = n + 2 * static_cast<Eigen::Index>(t), q = z + 1, u = inputs[t];
    g.A.block(0, z, n, 1) = ss.B.col(u);
    g.A(z, z) = -a;  // z' = -a z + q
    g.A(z, q) = 1.0;
    g.A(q, q) = -b;  // q' = -b q + b w
    // y = C x + D u + D1 u' with u = z and u' = q - a z.
    g.c(z) = ss.D(out, u) - a * ss.D1(out, u);
    g.c(q) = ss.D1(out, u);
    g.noise(q, q) = b * b * f.intensity;
  }
  return g;
}

}  // namespace

double stationary_variance(const StateSpace& ss, Eigen::Index out,
                           std::span<const Eigen::Index> inputs, const TrackFilter& filter) {
  check(ss, out, inputs, filter);
  const Augmented g = augment(ss, out, inputs, filter);
  const Eigen::MatrixXd P = solve_lyapunov(g.A, g.noise);
  return g.c * P * g.c.transpose();
}

double stationary_variance(const StateSpace& ss,
                           const std::vector<StateSpaceDerivative>& derivatives, Eigen::Index out,
                           std::span<const Eigen::Index> inputs, const TrackFilter& filter,
                           Eigen::VectorXd& gradient) {
  check(ss, out, inputs, filter);
  validate_state_space_derivatives(ss, derivatives);
  const Augmented g = augment(ss, out, inputs, filter);
  const Eigen::MatrixXd P = solve_lyapunov(g.A, g.noise);
  const Eigen::MatrixXd L = solve_lyapunov(g.A.transpose(), g.c.transpose() * g.c);
  const Eigen::Index n = ss.num_states();
  const double a = filter.low_corner;
  // Only the model's rows of A (its A and B columns) and c's model entries depend on p.
  const Eigen::MatrixXd PL = P * L;  // tr(L dA P) = sum_ij dA_ij (P L)_ji
  const Eigen::RowVectorXd cP = g.c * P;
  gradient.resize(static_cast<Eigen::Index>(derivatives.size()));
  for (std::size_t k = 0; k < derivatives.size(); ++k) {
    const StateSpaceDerivative& d = derivatives[k];
    double trace = (d.A.array() * PL.topLeftCorner(n, n).transpose().array()).sum();
    double dc = d.C.row(out).dot(cP.head(n));
    for (std::size_t t = 0; t < inputs.size(); ++t) {
      const Eigen::Index z = n + 2 * static_cast<Eigen::Index>(t), q = z + 1, u = inputs[t];
      trace += d.B.col(u).dot(PL.row(z).head(n).transpose());
      dc += (d.D(out, u) - a * d.D1(out, u)) * cP(z) + d.D1(out, u) * cP(q);
    }
    gradient(static_cast<Eigen::Index>(k)) = 2.0 * dc + 2.0 * trace;
  }
  return g.c * P * g.c.transpose();
}

Eigen::VectorXd stationary_variances(const StateSpace& ss, std::span<const DelayedTrack> tracks,
                                     const TrackFilter& filter, double delay) {
  std::vector<Eigen::Index> inputs;
  for (const DelayedTrack& t : tracks) {
    inputs.push_back(t.front);
    inputs.push_back(t.rear);
  }
  check(ss, 0, inputs, filter);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (inputs[i] == inputs[j]) {
        throw ModelError("stationary variance: input " + std::to_string(inputs[i]) +
                         " is fed by two tracks");
      }
    }
  }
  if (!(delay >= 0) || !std::isfinite(delay)) {
    throw ModelError("stationary variance: the track delay " + format_number(delay) +
                     " s must be finite and >= 0");
  }
  // The Lyapunov equation has a (meaningless) solution for an unstable model too, unless two
  // poles mirror each other: refuse it here, naming the pole.
  if (std::string why; !is_stable(ss, &why)) {
    throw ModelError("stationary variance: the model has no stationary state (" + why + ")");
  }
  const Eigen::Index n = ss.num_states(), N = 2 + 2 * n;
  const double a = filter.low_corner, b = filter.high_corner;
  Eigen::VectorXd variance = Eigen::VectorXd::Zero(ss.num_outputs());
  for (const DelayedTrack& t : tracks) {
    // Y = [z, q, x_f, x_r]: the track's filter, the model driven by z at the front input and a
    // second copy driven by the same z at the rear input (its response is the rear's, tau early).
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N), noise = Eigen::MatrixXd::Zero(N, N);
    A(0, 0) = -a;  // z' = -a z + q
    A(0, 1) = 1.0;
    A(1, 1) = -b;  // q' = -b q + b w
    noise(1, 1) = b * b * filter.intensity;
    Eigen::MatrixXd c_f = Eigen::MatrixXd::Zero(ss.num_outputs(), N), c_r = c_f;
    for (int copy = 0; copy < 2; ++copy) {
      const Eigen::Index x = 2 + copy * n, u = copy == 0 ? t.front : t.rear;
      Eigen::MatrixXd& c = copy == 0 ? c_f : c_r;
      A.block(x, x, n, n) = ss.A;
      A.block(x, 0, n, 1) = ss.B.col(u);
      c.middleCols(x, n) = ss.C;
      c.col(0) = ss.D.col(u) - a * ss.D1.col(u);  // y = C x + D z + D1 z', z' = q - a z
      c.col(1) = ss.D1.col(u);
    }
    const Eigen::MatrixXd Sigma = solve_lyapunov(A, noise);
    // E[Y(t) Y(t - tau)^T] = e^{A tau} Sigma for tau >= 0.
    const Eigen::MatrixXd lagged = (A * delay).exp() * Sigma;
    variance += (c_f * Sigma * c_f.transpose()).diagonal() +
                (c_r * Sigma * c_r.transpose()).diagonal() +
                2.0 * (c_f * lagged * c_r.transpose()).diagonal();
  }
  return variance;
}

}  // namespace hisnet::runtime
