#pragma once
/// \file
/// Allocation-free single-input, single-output response runs: the optimiser's hot loop.
/// The input samples and their hold coefficients are prepared once per load case; each run
/// uses one column of a Discretisation and one output row of the model.

#include <vector>

#include <Eigen/Dense>

#include "runtime/discretisation.h"
#include "runtime/input_history.h"

namespace hisnet::runtime {

/// One input channel of a load case, prepared for repeated runs.
struct ChannelInput {
  double step = 0.0;
  HoldOrder hold = HoldOrder::kCubicHermite;
  Eigen::Index num_samples = 0;
  /// Before this sample the input and its rate are zero, so the state stays at rest.
  Eigen::Index first_active = 0;
  std::vector<double> u;       ///< u_k
  std::vector<double> du;      ///< u'(t_k+) (output feedthrough)
  std::vector<double> coeffs;  ///< hold coefficients of step k at [k * p, (k+1) * p)
};

/// Extracts row `input` of history and precomputes its hold coefficients.
ChannelInput make_channel_input(const InputHistory& history, Eigen::Index input, HoldOrder hold);

/// y_k = c x_k + d u_k + d1 u'_k over the channel's samples.
struct ChannelOutput {
  Eigen::RowVectorXd c;
  double d = 0.0;
  double d1 = 0.0;
};

struct ChannelResult {
  double max = 0.0;       ///< max_k y_k (y = 0 before the first active sample counts)
  double min = 0.0;       ///< min_k y_k (e.g. roll to the other side in a fishhook)
  double peak_abs = 0.0;  ///< max_k |y_k|
  double rms = 0.0;       ///< sqrt(mean_k y_k^2) over all samples
  Eigen::Index peak_index = 0;
  bool finite = true;  ///< false if any y_k or the final state is not finite
};

/// Preallocated state buffers; reuse one per thread.
struct ChannelWorkspace {
  std::vector<double> x, next, c;
  void reserve(Eigen::Index num_states);
};

/// Runs x_{k+1} = Phi x_k + sum_j Gamma[j](:, column) c_{j,k} from x = 0 and returns the
/// signed extremes, peak and RMS of y. No allocation once the workspace holds num_states entries.
/// (A real-Schur variant with a quasi-triangular Phi was measured slower at 8-12 states: the
/// dense, fully unrolled loop vectorises better than the ragged triangular one.)
ChannelResult run_channel(const Discretisation& disc, Eigen::Index column,
                          const ChannelOutput& output, const ChannelInput& input,
                          ChannelWorkspace& workspace);

}  // namespace hisnet::runtime
