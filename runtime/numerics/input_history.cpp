#include "runtime/numerics/input_history.h"

#include <cmath>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {

void validate_input_history(const InputHistory& history, Eigen::Index num_inputs) {
  if (!(history.step > 0.0) || !std::isfinite(history.step)) {
    throw ModelError("input history: step h = " + format_number(history.step) +
                     " must be positive and finite");
  }
  if (history.u.rows() != num_inputs) {
    throw ModelError("input history has " + std::to_string(history.u.rows()) +
                     " inputs, the model has " + std::to_string(num_inputs));
  }
  if (history.u.cols() < 1) throw ModelError("input history has no samples");
  if (history.du.rows() != history.u.rows() || history.du.cols() != history.u.cols()) {
    throw ModelError("input history: du must have the shape of u");
  }
  if (history.du_left.size() != 0 &&
      (history.du_left.rows() != history.u.rows() || history.du_left.cols() != history.u.cols())) {
    throw ModelError("input history: du_left must be empty or have the shape of u");
  }
  if (!history.u.allFinite() || !history.du.allFinite() || !history.du_left.allFinite()) {
    throw ModelError("input history has non-finite samples");
  }
  if (history.mean.size() != 0) {
    if (history.mean.rows() != history.u.rows() || history.mean.cols() != history.u.cols() - 1) {
      throw ModelError("input history: mean must be empty or have one column per step");
    }
    if ((history.mean.array().isInf()).any()) {
      throw ModelError("input history has an infinite step mean (NaN marks steps without one)");
    }
  }
}

InputHistory zero_input_history(Eigen::Index num_inputs, Eigen::Index num_samples, double step) {
  InputHistory h;
  h.step = step;
  h.u = Eigen::MatrixXd::Zero(num_inputs, num_samples);
  h.du = Eigen::MatrixXd::Zero(num_inputs, num_samples);
  return h;
}

}  // namespace hisnet::runtime
