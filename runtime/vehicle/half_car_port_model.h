#pragma once
/// \file
/// Numeric state space of the 4-DOF roll-plane half-car whose HIS is given as pipelines with
/// port operators H = s Z (docs/MODEL.md §3.7, issue 13: a design at any location of the HIS).
/// The general form of runtime/vehicle/half_car_model.h: same inputs, outputs and state order.

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/parameters.h"
#include "runtime/vehicle/port_operator.h"

namespace hisnet::runtime {

/// x' = A x + B u, y = C x + D u + D1 u' with u = [z_rL, z_rR, M_x] and the 9 outputs of
/// half_car::kOutputNames; states: the 8 mechanical states of half_car::kMechanicalStateNames
/// (q, then v = q' - E u, E = M^-1 C_r), then each pipeline's remainder states (eta_A1.. for
/// pipelines[0], eta_B1.. for pipelines[1], ...). Each pipeline X is split H_X = M2 s^2 + M1 s +
/// M0 + R_X(s) (runtime/vehicle/port_split.h); with U_X = T^T A_e,X (4 x k, the generalised
/// forces of its port pressures) M2, M1, M0 enter the mass, damping and stiffness matrices as
/// U_X M U_X^T and R_X a minimal realisation (runtime/vehicle/port_realisation.h). The pipelines
/// carry all the hydraulics (valves included): nothing of R_u, R_l, R_a, C_A is added here. The
/// mechanical part is assembled numerically (Eigen), not from the generated closed form.
/// Throws ParameterError for invalid parameters and ModelError for an invalid pipeline
/// (validate_port_operator, labelled "pipeline A", "pipeline B", ...), a chamber that is the
/// port of no pipeline (a sealed chamber locks its strut) or of two, and a mass matrix that the
/// s^2 terms make non-positive-definite.
StateSpace half_car_port_state_space(const VehicleParameters& p,
                                     const std::vector<PortOperator>& pipelines);
/// The same, written into `out` (its matrices resized in place: no reallocation of out's
/// storage when it already has the layout; the assembly's temporaries still allocate).
void half_car_port_state_space(const VehicleParameters& p,
                               const std::vector<PortOperator>& pipelines, StateSpace& out);

/// Direct Laplace-domain solve of the same model, independent of the realisation:
/// [M0 s^2 + T^T K_s T + K_t(s) + sum_X U_X H_X(s) U_X^T] q = B_r(s) z_r + e_theta M_x, then
/// z_s, theta, zdd_s = s^2 z_s, Delta = T q, F = K_s Delta + sum_X A_e,X H_X(s) U_X^T q,
/// F_t = K_t(s) (z_r - z_u). 9 x 3, outputs and inputs as half_car_port_state_space. Checks the
/// pipelines as half_car_port_state_space does (except the mass matrix).
Eigen::MatrixXcd half_car_port_frequency_response(const VehicleParameters& p,
                                                  const std::vector<PortOperator>& pipelines,
                                                  std::complex<double> s);

}  // namespace hisnet::runtime
