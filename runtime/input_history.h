#pragma once
/// \file
/// Sampled inputs u_k = u(t_k) and rates u'_k at t_k = k h, the input of simulate().

#include <Eigen/Dense>

namespace hisnet::runtime {

/// Column k holds sample k (inputs x samples). du holds the right-sided rate u'(t_k+), used for
/// the output feedthrough D1 u' and as the starting slope of step k. du_left, when non-empty,
/// holds u'(t_k-), the slope at the end of step k-1; it differs from du only at kinks of the
/// input (e.g. the edges of a half-sine bump). Empty du_left means the input is C^1.
struct InputHistory {
  double step = 0.0;
  Eigen::MatrixXd u;
  Eigen::MatrixXd du;
  Eigen::MatrixXd du_left;

  Eigen::Index num_inputs() const { return u.rows(); }
  Eigen::Index num_samples() const { return u.cols(); }
  /// u'(t_k-): du_left when given, otherwise du.
  double rate_left(Eigen::Index input, Eigen::Index k) const {
    return du_left.size() == 0 ? du(input, k) : du_left(input, k);
  }
};

/// Throws ModelError unless the history has num_inputs rows, at least one sample, matching
/// shapes, finite entries and a step > 0.
void validate_input_history(const InputHistory& history, Eigen::Index num_inputs);

/// An all-zero history of num_samples samples.
InputHistory zero_input_history(Eigen::Index num_inputs, Eigen::Index num_samples, double step);

}  // namespace hisnet::runtime
