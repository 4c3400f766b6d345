#pragma once
/// \file
/// Sampled inputs u_k = u(t_k) and rates u'_k at t_k = k h, the input of simulate().

#include <limits>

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
  /// Mean of u over step k, (1/h) int_{t_k}^{t_k+1} u dt, for steps with a kink of the input
  /// strictly inside (column k of inputs x (samples - 1); NaN for the other steps); empty when
  /// the input has no such kinks. The hold polynomial of those steps then keeps u_k, u'(t_k+),
  /// u_{k+1} and this mean (discretisation.h constrain_hold_mean) instead of u'(t_{k+1}-), so
  /// a kink between samples costs O(|A| h) less accuracy (docs/MODEL.md §5.4).
  Eigen::MatrixXd mean;

  Eigen::Index num_inputs() const { return u.rows(); }
  Eigen::Index num_samples() const { return u.cols(); }
  /// u'(t_k-): du_left when given, otherwise du.
  double rate_left(Eigen::Index input, Eigen::Index k) const {
    return du_left.size() == 0 ? du(input, k) : du_left(input, k);
  }
  /// The mean over step k when given (see mean), else NaN.
  double step_mean(Eigen::Index input, Eigen::Index k) const {
    return mean.size() == 0 ? std::numeric_limits<double>::quiet_NaN() : mean(input, k);
  }
};

/// Throws ModelError unless the history has num_inputs rows, at least one sample, matching
/// shapes, finite entries and a step > 0.
void validate_input_history(const InputHistory& history, Eigen::Index num_inputs);

/// An all-zero history of num_samples samples.
InputHistory zero_input_history(Eigen::Index num_inputs, Eigen::Index num_samples, double step);

}  // namespace hisnet::runtime
