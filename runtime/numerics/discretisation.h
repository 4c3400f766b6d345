#pragma once
/// \file
/// Exact discretisation of x' = A x + B u for inputs that are polynomial in time over each step
/// (docs/MODEL.md §10), by one block matrix exponential (Van Loan).

#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/state_space.h"

namespace hisnet::runtime {

/// How the input is interpolated between samples t_k and t_{k+1} = t_k + h.
enum class HoldOrder {
  /// Linear between u_k and u_{k+1} (first-order hold). Local input error h^2/8 |u''|; its mean
  /// -h^2/12 u'' biases a half-sine response by ~(omega h)^2/12, 8e-5 for the default bump.
  kFirstOrder,
  /// Cubic Hermite through (u_k, u'_k) and (u_{k+1}, u'_{k+1}); uses the analytic rate samples.
  /// Error O(h^4) for smooth inputs; exact at kinks that fall on samples when one-sided rates
  /// are given (InputHistory::du_left).
  kCubicHermite,
};

/// Number of polynomial coefficients per input and step: 2 (first order) or 4 (cubic).
int hold_coefficient_count(HoldOrder hold);

/// x_{k+1} = Phi x_k + sum_j Gamma[j] c_j, where u(t_k + tau h) = sum_j c_j tau^j on tau in [0,1].
struct Discretisation {
  double step = 0.0;
  HoldOrder hold = HoldOrder::kCubicHermite;
  Eigen::MatrixXd Phi;  ///< e^{A h}
  std::vector<Eigen::MatrixXd>
      Gamma;  ///< n x m each; Gamma[j] = int_0^1 e^{A h (1-tau)} h B tau^j dtau
};

/// Discretises (A, B). Gamma[j] = j! E_j from the top block row of
/// expm([[A h, B h, 0..], [0, 0, I, 0..], ..., [0 .. 0]]) (for first order this is exactly
/// expm([[A, B, 0], [0, 0, I/h], [0, 0, 0]] h)). Input columns are scaled to unit norm inside
/// the exponential (an exact similarity) so tiny and large columns keep their relative accuracy.
/// Throws OptionError unless step > 0 and finite.
Discretisation discretise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double step,
                          HoldOrder hold);

/// Discretises the listed input columns of ss (all columns when input_columns is empty).
Discretisation discretise(const StateSpace& ss, double step, HoldOrder hold,
                          const std::vector<Eigen::Index>& input_columns = {});

/// Hold coefficients c_0..c_{p-1} of one input over one step, from the samples u_k, u_{k+1}
/// and the one-sided rates u'(t_k+) and u'(t_{k+1}-) (the rates are unused by kFirstOrder).
void hold_coefficients(HoldOrder hold, double step, double u_k, double du_k_right, double u_next,
                       double du_next_left, double* c);

/// For a step with a kink of the input inside: replaces the cubic's end-slope condition by the
/// step's exact mean (1/h) int u dt, keeping u_k, u'(t_k+) and u_{k+1}. The state error of the
/// step then starts at O(|A| h) times the hold error's first moment instead of its mean.
/// A no-op for the first-order hold.
void constrain_hold_mean(HoldOrder hold, double step, double du_k_right, double u_next, double mean,
                         double* c);

}  // namespace hisnet::runtime
