#include "runtime/numerics/simulator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/numerics/inter_sample_extremum.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {

namespace {

// The hold coefficients of every input over step k.
void fill_hold(const InputHistory& history, const SimulationOptions& options, Eigen::Index k,
               Eigen::MatrixXd& c) {
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    double coeffs[4];
    hold_coefficients(options.hold, options.step, history.u(i, k), history.du(i, k),
                      history.u(i, k + 1), history.rate_left(i, k + 1), coeffs);
    if (const double mean = history.step_mean(i, k); !std::isnan(mean)) {
      constrain_hold_mean(options.hold, options.step, history.du(i, k), history.u(i, k + 1), mean,
                          coeffs);
    }
    for (Eigen::Index j = 0; j < c.cols(); ++j) c(i, j) = coeffs[j];
  }
}

// Running continuous-time extremes of every output (docs/MODEL.md §5.4).
class ContinuousExtremes {
 public:
  ContinuousExtremes(const StateSpace& ss, double step)
      : ss_(ss),
        h_(step),
        CA_(ss.C * ss.A),
        CAA_(CA_ * ss.A),
        CB_(ss.C * ss.B),
        CAB_(CA_ * ss.B),
        prev_(static_cast<std::size_t>(ss.num_outputs())),
        max(Eigen::VectorXd::Zero(ss.num_outputs())),
        min(Eigen::VectorXd::Zero(ss.num_outputs())) {}

  // x = x_k; left/right: the hold coefficients of steps k-1 and k (null at the ends).
  void sample(const Eigen::VectorXd& x, const InputHistory& in, Eigen::Index k,
              const Eigen::MatrixXd* left, const Eigen::MatrixXd* right) {
    const Eigen::Index m = ss_.num_inputs();
    Eigen::VectorXd u = in.u.col(k), du_r = in.du.col(k), du_l(m);
    Eigen::VectorXd dd_r = Eigen::VectorXd::Zero(m), dd_l = dd_r, d3_r = dd_r, d3_l = dd_r;
    const double h2 = h_ * h_;
    for (Eigen::Index i = 0; i < m; ++i) {
      du_l(i) = in.rate_left(i, k);
      if (right && right->cols() == 4) {
        dd_r(i) = 2.0 * (*right)(i, 2) / h2;
        d3_r(i) = 6.0 * (*right)(i, 3) / (h2 * h_);
      }
      if (left && left->cols() == 4) {
        dd_l(i) = (2.0 * (*left)(i, 2) + 6.0 * (*left)(i, 3)) / h2;
        d3_l(i) = 6.0 * (*left)(i, 3) / (h2 * h_);
      }
    }
    const Eigen::VectorXd cx = ss_.C * x + ss_.D * u, cax = CA_ * x + CB_ * u,
                          caax = CAA_ * x + CAB_ * u;
    for (Eigen::Index j = 0; j < ss_.num_outputs(); ++j) {
      const auto jet = [&](const Eigen::VectorXd& du, const Eigen::VectorXd& dd,
                           const Eigen::VectorXd& d3) {
        return Jet{cx(j) + ss_.D1.row(j).dot(du),
                   cax(j) + ss_.D.row(j).dot(du) + ss_.D1.row(j).dot(dd),
                   caax(j) + CB_.row(j).dot(du) + ss_.D.row(j).dot(dd) + ss_.D1.row(j).dot(d3)};
      };
      const Jet l = jet(du_l, dd_l, d3_l), r = jet(du_r, dd_r, d3_r);
      note(j, l.y);
      note(j, r.y);
      if (k > 0 && has_interior_extremum(prev_[static_cast<std::size_t>(j)], l)) {
        note(j, hermite_extremum(prev_[static_cast<std::size_t>(j)], l, h_));
      }
      prev_[static_cast<std::size_t>(j)] = r;
    }
  }

 private:
  void note(Eigen::Index j, double y) {
    max(j) = std::max(max(j), y);
    min(j) = std::min(min(j), y);
  }
  const StateSpace& ss_;
  double h_;
  Eigen::MatrixXd CA_, CAA_, CB_, CAB_;
  std::vector<Jet> prev_;

 public:
  Eigen::VectorXd max, min;
};

}  // namespace

SimulationResult simulate(const StateSpace& ss, const InputHistory& history,
                          const SimulationOptions& options) {
  validate_state_space(ss);
  validate_input_history(history, ss.num_inputs());
  if (std::abs(history.step - options.step) > 1e-12 * options.step) {
    throw ModelError("simulate: input history step " + format_number(history.step) +
                     " s differs from the simulation step " + format_number(options.step) + " s");
  }
  const Discretisation disc = discretise(ss, options.step, options.hold);
  const Eigen::Index n = ss.num_states(), m = ss.num_inputs(), N = history.num_samples();
  const int p = hold_coefficient_count(options.hold);

  SimulationResult result;
  result.output_names = ss.output_names;
  result.time.resize(static_cast<std::size_t>(N));
  result.outputs.resize(N, ss.num_outputs());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), next(n);
  Eigen::MatrixXd c(m, p), c_prev = Eigen::MatrixXd::Zero(m, p);
  ContinuousExtremes extremes(ss, options.step);
  for (Eigen::Index k = 0; k < N; ++k) {
    result.time[static_cast<std::size_t>(k)] = static_cast<double>(k) * options.step;
    result.outputs.row(k).noalias() =
        (ss.C * x + ss.D * history.u.col(k) + ss.D1 * history.du.col(k)).transpose();
    if (k + 1 < N) fill_hold(history, options, k, c);
    extremes.sample(x, history, k, k > 0 ? &c_prev : nullptr, k + 1 < N ? &c : nullptr);
    if (k + 1 == N) break;
    c_prev = c;
    next.noalias() = disc.Phi * x;
    for (int j = 0; j < p; ++j)
      next.noalias() += disc.Gamma[static_cast<std::size_t>(j)] * c.col(j);
    x.swap(next);
  }
  result.max = extremes.max;
  result.min = extremes.min;

  std::string why;
  if (!is_stable(ss, &why)) {
    result.status = SimulationStatus::kUnstable;
    result.message = why;
  }
  if (!result.outputs.allFinite()) {
    for (Eigen::Index k = 0; k < N; ++k) {
      for (Eigen::Index j = 0; j < result.outputs.cols(); ++j) {
        if (std::isfinite(result.outputs(k, j))) continue;
        result.status = SimulationStatus::kNonFinite;
        result.message = "output " + ss.output_names[static_cast<std::size_t>(j)] +
                         " is not finite at t = " + format_number(result.time[k]) + " s (sample " +
                         std::to_string(k) + ")" + (why.empty() ? std::string() : "; " + why);
        return result;
      }
    }
  }
  return result;
}

}  // namespace hisnet::runtime
