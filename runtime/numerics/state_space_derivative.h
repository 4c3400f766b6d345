#pragma once
/// \file
/// The derivative of a state space with respect to one parameter (docs/MODEL.md §10.1): the
/// entrywise dA/dp, dB/dp, dC/dp, dD/dp, dD1/dp of x' = A x + B u, y = C x + D u + D1 u', in the
/// same realisation (the same state coordinates) as the state space it belongs to.

#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/state_space.h"

namespace hisnet::runtime {

struct StateSpaceDerivative {
  Eigen::MatrixXd A, B, C, D, D1;  ///< same shapes as the state space's
};

/// Throws ModelError unless every derivative has the shapes of ss and finite entries; the
/// message names the parameter (its position in derivatives) and the matrix.
void validate_state_space_derivatives(const StateSpace& ss,
                                      const std::vector<StateSpaceDerivative>& derivatives);

}  // namespace hisnet::runtime
