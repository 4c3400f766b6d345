#pragma once
/// \file
/// The exact discretisation of x' = A x + B u together with its parameter derivatives
/// (docs/MODEL.md §10.1): for each parameter p_i the sensitivity x_i = dx/dp_i obeys
/// x_i' = A x_i + dA_i x + dB_i u, so the augmented system [[A, 0], [dA_i, A]], [B; dB_i] has
/// the exact discretisation [[Phi, 0], [dPhi_i, Phi]], [Gamma_j; dGamma_ij] (Van Loan), where
/// dPhi_i and dGamma_ij are the exact derivatives of e^{A h} and Gamma_j.

#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/state_space.h"
#include "runtime/numerics/state_space_derivative.h"

namespace hisnet::runtime {

/// How the sensitivities' exponentials are formed (the results agree to rounding).
enum class SensitivityBlocks {
  /// One exponential of the 2n-state augmented system per parameter (the default: measured
  /// faster than kStacked for n = 8..12, n_p = 4, docs/BENCHMARKS.md).
  kPerParameter,
  /// One exponential of the block-lower-triangular (1 + n_p) n-state system.
  kStacked,
};

struct SensitivityDiscretisation {
  /// Phi, Gamma of (A, B): the same call (hence the same numbers) as discretise().
  Discretisation nominal;
  std::vector<Eigen::MatrixXd> dPhi;                 ///< dPhi[i] = d e^{A h} / dp_i (n x n)
  std::vector<std::vector<Eigen::MatrixXd>> dGamma;  ///< dGamma[i][j] = d Gamma[j] / dp_i (n x m)

  Eigen::Index num_parameters() const { return static_cast<Eigen::Index>(dPhi.size()); }
};

/// Discretises the listed input columns of ss (all when empty) and their derivatives. Each
/// parameter's derivative block enters the exponential scaled by a power of two that makes
/// |dA_i|, |dB_i| comparable to |A|, |B| (an exact similarity, undone afterwards): physical
/// parameters span 1e-13..1e11, and an unscaled dA/dC_A ~ 1e21 |A| would make the exponential's
/// scaling and squaring lose the nominal blocks' accuracy. A parameter with dA = dB = 0 needs
/// no exponential (dPhi = dGamma = 0). Throws ModelError for mismatched shapes.
SensitivityDiscretisation discretise_with_sensitivities(
    const StateSpace& ss, const std::vector<StateSpaceDerivative>& derivatives, double step,
    HoldOrder hold, const std::vector<Eigen::Index>& input_columns = {},
    SensitivityBlocks blocks = SensitivityBlocks::kPerParameter);

}  // namespace hisnet::runtime
