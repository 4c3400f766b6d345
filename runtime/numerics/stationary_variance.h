#pragma once
/// \file
/// The stationary variance of one output of an LTI model driven by independent random road
/// tracks (docs/MODEL.md §5.6): each track is white noise through a fixed second-order shaping
/// filter, the model and the filters form one augmented system, and the variance is
/// c P c^T with A P + P A^T + G W G^T = 0 (runtime/numerics/lyapunov.h). Exact for every pole
/// placement; the gradient comes from one adjoint Lyapunov solve.

#include <span>
#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/state_space.h"
#include "runtime/numerics/state_space_derivative.h"

namespace hisnet::runtime {

/// One road track z(t) as filtered white noise: z = q / (s + a), q = b / (s + b) w, with
/// E[w(t) w(t')] = W delta(t - t'). The model's input is z and its rate z' = q - a z, both
/// states of the filter, so an output's direct dependence on the input rate (D1) is finite.
struct TrackFilter {
  double low_corner = 1.0;   ///< a (rad/s) > 0: below it the displacement spectrum is flat
  double high_corner = 1e3;  ///< b (rad/s) > a: above it the rate spectrum rolls off
  double intensity = 1e-3;   ///< W (m^2/s) > 0: the rate's two-sided spectral density
};

/// Var y_out in the stationary state when each input in `inputs` is an independent track
/// through `filter` and every other input is zero. Throws ModelError when ss is not stable (the
/// Lyapunov equation has no unique solution), an index is out of range or the filter is not
/// 0 < a < b, W > 0.
double stationary_variance(const StateSpace& ss, Eigen::Index out,
                           std::span<const Eigen::Index> inputs, const TrackFilter& filter);

/// The same and d Var / d p_k for the parameters whose state-space derivatives are given (one
/// entry of `gradient` per derivative): 2 dc P c^T + 2 tr(L dA P), with L the adjoint solution
/// of A^T L + L A + c^T c = 0 (the shaping filter does not depend on p).
double stationary_variance(const StateSpace& ss,
                           const std::vector<StateSpaceDerivative>& derivatives, Eigen::Index out,
                           std::span<const Eigen::Index> inputs, const TrackFilter& filter,
                           Eigen::VectorXd& gradient);

/// One road track met by two inputs of the model, the second `delay` later than the first: a
/// front and a rear wheel on one side of a car (docs/MODEL.md §5.7).
struct DelayedTrack {
  Eigen::Index front = 0;
  Eigen::Index rear = 0;
};

/// Var y_i of every output in the stationary state when each DelayedTrack is an independent
/// track through `filter`, its front input the track and its rear input the same track `delay`
/// seconds later, every other input zero. Exact, with no rational stand-in for e^{-s tau}: per
/// track, the response is y = y_f(t) + y_r(t - tau) with y_f, y_r the responses of the front
/// and the rear input to the undelayed track, so with Y = [filter; x_f; x_r] (one filter driving
/// two copies of the model), Sigma its stationary covariance (one Lyapunov solve) and
/// E[Y(t) Y(t - tau)^T] = e^{A_Y tau} Sigma,
///   Var y = c_f Sigma c_f^T + c_r Sigma c_r^T + 2 c_f e^{A_Y tau} Sigma c_r^T
/// (docs/MODEL.md §5.7), summed over the independent tracks. Throws ModelError as
/// stationary_variance, for a model that is not stable (is_stable), a delay < 0 or not finite,
/// and an input used twice.
Eigen::VectorXd stationary_variances(const StateSpace& ss, std::span<const DelayedTrack> tracks,
                                     const TrackFilter& filter, double delay);

}  // namespace hisnet::runtime
