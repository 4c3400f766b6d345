#pragma once
/// \file
/// Allocation-free single-input, single-output response runs: the optimiser's hot loop.
/// The input samples and their hold coefficients are prepared once per load case; each run
/// uses one column of a Discretisation and one output row of the model.
///
/// Extremes are those of the continuous-time response, not of its samples (docs/MODEL.md
/// §5.4): at every sample both one-sided limits y(t_k-) and y(t_k+) count (they differ where
/// the input rate jumps and the output has a feedthrough D1 u', e.g. a series inertance at a
/// bump edge), and between two samples whose one-sided slopes change sign the extremum of the
/// quintic Hermite interpolant through (y, y', y'') at both ends is taken. The derivatives are
/// exact at the samples (y' = c (A x + B u) + d u' + d1 u'', y'' = c A^2 x + c A B u + c B u' +
/// d u'' + d1 u'''), so the refined extremum is within O((omega h)^6) of the true one: about
/// 1e-8 relative for a 50 Hz mode at h = 1 ms.

#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/input_history.h"
#include "runtime/numerics/state_space.h"

namespace hisnet::runtime {

/// One input channel of a load case, prepared for repeated runs.
struct ChannelInput {
  double step = 0.0;
  HoldOrder hold = HoldOrder::kCubicHermite;
  Eigen::Index num_samples = 0;
  /// Before this sample the input and its rate are zero, so the state stays at rest.
  Eigen::Index first_active = 0;
  std::vector<double> u;          ///< u_k
  std::vector<double> du;         ///< u'(t_k+) (output feedthrough)
  std::vector<double> du_left;    ///< u'(t_k-)
  std::vector<double> ddu;        ///< u''(t_k+) of the hold polynomial of step k
  std::vector<double> ddu_left;   ///< u''(t_k-) of the hold polynomial of step k-1
  std::vector<double> dddu;       ///< u'''(t_k+) of the hold polynomial of step k
  std::vector<double> dddu_left;  ///< u'''(t_k-) of the hold polynomial of step k-1
  std::vector<double> coeffs;     ///< hold coefficients of step k at [k * p, (k+1) * p)
};

/// Extracts row `input` of history and precomputes its hold coefficients.
ChannelInput make_channel_input(const InputHistory& history, Eigen::Index input, HoldOrder hold);

/// y = c x + d u + d1 u' of one output row for one input column, with the row's derivative
/// terms y' = c_a x + c_b u + d u' + d1 u'' and y'' = c_aa x + c_ab u + c_b u' + d u'' + d1 u'''
/// (c_a = c A, c_b = c B(:, input), c_aa = c A^2, c_ab = c A B(:, input)).
struct ChannelOutput {
  Eigen::RowVectorXd c;
  double d = 0.0;
  double d1 = 0.0;
  Eigen::RowVectorXd c_a;   ///< c A (same length as c)
  double c_b = 0.0;         ///< c B(:, input)
  Eigen::RowVectorXd c_aa;  ///< c A^2
  double c_ab = 0.0;        ///< c A B(:, input)
};

/// The channel output of output row `output` and input column `input` of ss.
ChannelOutput make_channel_output(const StateSpace& ss, Eigen::Index output, Eigen::Index input);

struct ChannelResult {
  double max = 0.0;             ///< max_t y(t) (y = 0 before the first active sample counts)
  double min = 0.0;             ///< min_t y(t) (e.g. roll to the other side in a fishhook)
  double peak_abs = 0.0;        ///< max_t |y(t)| = max(max, -min)
  double rms = 0.0;             ///< sqrt(mean_k y_k^2) over all samples (y_k = y(t_k+))
  Eigen::Index peak_index = 0;  ///< the sample at or just before the peak of |y|
  bool finite = true;           ///< false if any y_k or the final state is not finite
};

/// Preallocated state buffers; reuse one per thread.
struct ChannelWorkspace {
  std::vector<double> x, next, prev, c, c_a, c_aa;
  void reserve(Eigen::Index num_states);
};

/// Runs x_{k+1} = Phi x_k + sum_j Gamma[j](:, column) c_{j,k} from x = 0 and returns the
/// signed continuous-time extremes, peak and RMS of y. No allocation once the workspace holds
/// num_states entries. (A real-Schur variant with a quasi-triangular Phi was measured slower at
/// 8-12 states: the dense, fully unrolled loop vectorises better than the ragged triangular one.)
ChannelResult run_channel(const Discretisation& disc, Eigen::Index column,
                          const ChannelOutput& output, const ChannelInput& input,
                          ChannelWorkspace& workspace);

}  // namespace hisnet::runtime
