#pragma once
/// \file
/// The buffers of the adjoint channel kernel (adjoint_channel.h), apart so that the forward
/// kernel's workspace (sensitivity_channel.h) can hold one.

#include <Eigen/Dense>

namespace hisnet::runtime {

/// Preallocated buffers; reuse one per thread.
struct AdjointWorkspace {
  Eigen::MatrixXd X;   ///< n x K: the nominal state at every active sample
  Eigen::MatrixXd Mu;  ///< n x K: the adjoint of one extremum
  Eigen::MatrixXd M;   ///< n x n: sum_l mu_l x_l^T
  Eigen::MatrixXd G;   ///< n x P: sum_l mu_l g_l^T
  void reserve(Eigen::Index num_states, Eigen::Index num_samples, int hold_coefficients);
};

}  // namespace hisnet::runtime
