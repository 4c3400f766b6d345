#pragma once
/// \file
/// A response channel run (runtime/numerics/response_channel.h) together with the parameter
/// gradients of its continuous-time extremes (docs/MODEL.md §10.1). The sensitivities x_i = dx/dp_i
/// are stepped with the exact derivative of the discretisation (sensitivity_discretisation.h), and
/// the gradient of an extremum is the sensitivity y_i = dy/dp_i at the extremum's location
/// (envelope theorem): the same one-sided limit y_i(t_k-) or y_i(t_k+) at a sample, and the
/// quintic Hermite interpolant of y_i through its exact jets at the inter-sample stationary
/// point t* of y's interpolant (dy/dt = 0 there, so t*'s own motion does not contribute). The
/// result is the exact derivative of the computed (discretised, interpolated) extremum; where
/// two candidates tie for the extremum it is the gradient of the branch kept (the earliest).

#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/adjoint_workspace.h"
#include "runtime/numerics/response_channel.h"
#include "runtime/numerics/sensitivity_discretisation.h"
#include "runtime/numerics/state_space.h"
#include "runtime/numerics/state_space_derivative.h"

namespace hisnet::runtime {

/// One output row for one input column, with each parameter's sensitivity row: y_i =
/// dc_i x + c x_i + dd_i u + dd1_i u' and its derivative terms (the output of the augmented
/// system [[A, 0], [dA_i, A]], [B; dB_i], [dC_i, C], dD_i, dD1_i).
struct SensitivityChannelOutput {
  ChannelOutput nominal;
  /// Per parameter: the first n entries of the augmented row (c, c_a, c_aa) act on x, its last
  /// n are those of the nominal row (acting on x_i), so only the first n are kept; d, d1 are
  /// dD_i, dD1_i; c_b, c_ab the augmented row's (dc b + c db, (dc A + c dA) b + c A db).
  std::vector<ChannelOutput> sensitivity;
};

SensitivityChannelOutput make_sensitivity_channel_output(
    const StateSpace& ss, const std::vector<StateSpaceDerivative>& derivatives, Eigen::Index output,
    Eigen::Index input);

/// Where an extremum was attained.
struct ExtremumLocation {
  enum Kind {
    kRest,         ///< y = 0 before the first active sample (gradient 0)
    kSampleRight,  ///< y(t_k+) at sample k
    kSampleLeft,   ///< y(t_k-) at sample k (differs from t_k+ where a D1 u' jumps)
    kInterSample,  ///< the interpolant's stationary point at t_k + tau h
  };
  Kind kind = kRest;
  Eigen::Index sample = 0;
  double tau = 0.0;  ///< kInterSample only
};

struct SensitivityChannelResult {
  ChannelResult value;      ///< as run_channel (finite also covers the sensitivities)
  Eigen::VectorXd d_max;    ///< d value.max / dp
  Eigen::VectorXd d_min;    ///< d value.min / dp
  Eigen::VectorXd d_rms;    ///< d value.rms / dp (empty unless asked for)
  ExtremumLocation at_max;  ///< where value.max was attained
  ExtremumLocation at_min;
};

/// Preallocated buffers; reuse one per thread.
struct SensitivityWorkspace {
  std::vector<double> x, next, prev;  ///< (1 + n_p) n: x, then x_1 .. x_np
  std::vector<const double*> gamma;   ///< (1 + n_p) p input columns
  std::vector<const double*> dphi;    ///< n_p
  Eigen::VectorXd d_max, d_min, d_sumsq;
  AdjointWorkspace adjoint;  ///< for run_channel_with_adjoint (adjoint_channel.h)
  void reserve(Eigen::Index num_states, Eigen::Index num_parameters, int hold_coefficients);
};

/// Throws ModelError, naming `caller`, unless the discretisation, the channel output (its rows
/// and one sensitivity per parameter), the input column and the channel input (its step and
/// hold) belong together. Shared by both gradient kernels (this one and adjoint_channel.h).
void check_sensitivity_channel_arguments(const SensitivityDiscretisation& disc, Eigen::Index column,
                                         const SensitivityChannelOutput& output,
                                         const ChannelInput& input, const char* caller);

/// run_channel with gradients. Steps x and all x_i together (x_i' = Phi x_i + dPhi_i x +
/// sum_j dGamma_ij c_j: (1 + 2 n_p) n^2 per step), evaluating y_i only where an extremum
/// improves (and at every sample when with_rms_gradient). No allocation in the step loop once
/// the workspace is sized (the result's three vectors are the only allocations). Throws
/// ModelError when the pieces do not match.
SensitivityChannelResult run_channel_with_sensitivities(const SensitivityDiscretisation& disc,
                                                        Eigen::Index column,
                                                        const SensitivityChannelOutput& output,
                                                        const ChannelInput& input,
                                                        SensitivityWorkspace& workspace,
                                                        bool with_rms_gradient = false);

}  // namespace hisnet::runtime
