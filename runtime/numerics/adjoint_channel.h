#pragma once
/// \file
/// The gradients of a response channel's continuous-time extremes by an adjoint (backward)
/// pass instead of forward sensitivities (docs/MODEL.md §10.1, docs/BENCHMARKS.md). The same
/// numbers as run_channel_with_sensitivities (sensitivity_channel.h) to rounding, at a cost that
/// does not grow with the number of parameters in the step loop:
///
/// * forward: the nominal state x_k alone (n^2 per step), stored for every sample, and the
///   locations of the two extremes (the same candidates, one-sided limits and inter-sample
///   stationary points, in the same arithmetic as the forward-sensitivity kernel);
/// * backward, once per extremum and only from its sample down to the first active one: an
///   extremum's gradient is e_i + sum_t w_t x_i,t, a linear functional of the state sensitivity
///   at one sample (w = c) or at the two ends of a step (w from the quintic Hermite weights).
///   With x_i,{l+1} = Phi x_i,l + r_i,l, r_i,l = dPhi_i x_l + sum_j dGamma_ij g_l,j, that sum is
///   sum_l mu_l . r_i,l for the adjoint mu_{l} = Phi^T mu_{l+1} + w_{l+1} (n^2 per step), so
///   the gradient is <dPhi_i, M> + sum_j dGamma_ij . G_j with M = sum_l mu_l x_l^T and
///   G_j = sum_l mu_l g_l,j, both one matrix product over the stored trajectories.
///
/// The RMS gradient needs every sample and stays with the forward kernel.

#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/adjoint_workspace.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/sensitivity_channel.h"
#include "runtime/numerics/sensitivity_discretisation.h"

namespace hisnet::runtime {

/// The value and the gradients of max and min of one channel (d_rms stays empty), as
/// run_channel_with_sensitivities(disc, column, output, input, ws, false). Throws ModelError
/// when the pieces do not match.
SensitivityChannelResult run_channel_with_adjoint(const SensitivityDiscretisation& disc,
                                                  Eigen::Index column,
                                                  const SensitivityChannelOutput& output,
                                                  const ChannelInput& input,
                                                  AdjointWorkspace& workspace);

}  // namespace hisnet::runtime
