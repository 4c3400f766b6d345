#pragma once
/// \file
/// The half-car state space together with its exact derivatives with respect to the parameters
/// of its branch operators (docs/MODEL.md §10.1): the chain element values -> G(s) = P/Q (the
/// generated branch Jacobian, done by the caller) -> the split g2 s^2 + g1 s + g0 + r/Q
/// (differentiated long division) -> the mechanical closed form (the generated Jacobian of
/// generated/half_car_state_space.cpp with respect to g0, g1, g2) and the remainders'
/// realisations -> A, B, C, D, D1.
///
/// The realisation differs from half_car_state_space's: derivatives need coordinates that move
/// smoothly with the parameters, and the Arnoldi reduction there does not. The remainders are
/// realised here in the observable companion form of the frequency-scaled denominator (all
/// deg Q states, the scales omega_0 and the balancing power of two frozen at the point), so
/// outputs agree with half_car_state_space's to rounding while the state coordinates differ.

#include <vector>

#include "runtime/numerics/state_space.h"
#include "runtime/numerics/state_space_derivative.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime {

/// dP/dp and dQ/dp of one branch operator (ascending powers of s; entries past the end are 0).
struct BranchOperatorDerivative {
  Polynomial P, Q;
};

/// Builds ss (as half_car_state_space, in the realisation described above) and, for each
/// parameter k, dss[k] = d ss / d p_k, given each pipeline's branch operator and its derivatives
/// (d_A.size() == d_B.size(): one entry per parameter; a parameter that does not enter a
/// pipeline has zero polynomials there). Throws as half_car_state_space, and ModelError when the
/// derivative counts differ.
void half_car_state_space_with_derivatives(const VehicleParameters& p,
                                           const BranchOperator& branch_A,
                                           const std::vector<BranchOperatorDerivative>& d_A,
                                           const BranchOperator& branch_B,
                                           const std::vector<BranchOperatorDerivative>& d_B,
                                           StateSpace& ss, std::vector<StateSpaceDerivative>& dss);

}  // namespace hisnet::runtime
