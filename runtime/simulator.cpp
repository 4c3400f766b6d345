#include "runtime/simulator.h"

#include <cmath>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/number_format.h"

namespace hisnet::runtime {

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
  Eigen::MatrixXd c(m, p);
  for (Eigen::Index k = 0; k < N; ++k) {
    result.time[static_cast<std::size_t>(k)] = static_cast<double>(k) * options.step;
    result.outputs.row(k).noalias() =
        (ss.C * x + ss.D * history.u.col(k) + ss.D1 * history.du.col(k)).transpose();
    if (k + 1 == N) break;
    for (Eigen::Index i = 0; i < m; ++i) {
      double coeffs[4];
      hold_coefficients(options.hold, options.step, history.u(i, k), history.du(i, k),
                        history.u(i, k + 1), history.rate_left(i, k + 1), coeffs);
      for (int j = 0; j < p; ++j) c(i, j) = coeffs[j];
    }
    next.noalias() = disc.Phi * x;
    for (int j = 0; j < p; ++j)
      next.noalias() += disc.Gamma[static_cast<std::size_t>(j)] * c.col(j);
    x.swap(next);
  }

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
