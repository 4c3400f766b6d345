#pragma once
/// \file
/// Numeric state space of the 4-DOF roll-plane half-car with an anti-roll HIS (docs/MODEL.md §2,
/// §3.4).

#include <array>
#include <string_view>

#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime::half_car {

/// Inputs u = [z_rL, z_rR, M_x] (road under each tyre, m; roll moment, N m, same sign as theta).
enum Input : int { kZrL = 0, kZrR = 1, kMx = 2 };
inline constexpr std::array<std::string_view, 3> kInputNames{"z_rL", "z_rR", "M_x"};

/// Outputs: heave, roll, body vertical acceleration, strut compressions, total strut forces
/// F_i = k_i Delta_i + F_h,i (push body up, wheel down), dynamic tyre forces (docs/MODEL.md §2).
enum Output : int { kZs = 0, kTheta, kZddS, kDeltaL, kDeltaR, kFL, kFR, kFtL, kFtR };
inline constexpr std::array<std::string_view, 9> kOutputNames{
    "z_s", "theta", "zdd_s", "Delta_L", "Delta_R", "F_L", "F_R", "F_tL", "F_tR"};

/// Mechanical states: q = [z_s, theta, z_uL, z_uR], then the shifted velocities
/// v = q' - E u with E = M_eff^-1 C_r (C_r: tyre damping on z_r), which keeps u' out of the
/// state equation; then the branch states eta_A1.., eta_B1.. (scaled, no physical unit).
inline constexpr std::array<std::string_view, 8> kMechanicalStateNames{
    "z_s", "theta", "z_uL", "z_uR", "v_z_s", "v_theta", "v_z_uL", "v_z_uR"};

}  // namespace hisnet::runtime::half_car

namespace hisnet::runtime {

/// Builds x' = A x + B u, y = C x + D u + D1 u' for the half-car whose pipelines have branch
/// operators G_A, G_B (docs/MODEL.md §3.4). Each G is split as g2 s^2 + g1 s + g0 + r/Q: g2 a a^T
/// enters the mass matrix, g1 a a^T the damping, g0 a a^T the stiffness (through T), and r/Q a
/// minimal realisation with at most deg Q states per pipeline (no integrator for the accumulator
/// pressure). The mechanical part (A, B, C, D, D1 of the 8 mechanical states and how the
/// remainders couple in) is the generated closed form generated/half_car_state_space.cpp; the
/// remainders' realisations are runtime/vehicle/branch_realisation.h. Throws ParameterError for
/// invalid parameters and ModelError for invalid branches or a mass matrix that the inertance terms
/// make non-positive-definite.
StateSpace half_car_state_space(const VehicleParameters& p, const BranchOperator& branch_A,
                                const BranchOperator& branch_B);
/// The same, written into `out`, reusing its storage: no allocation when `out` already holds a
/// state space of the same layout (the optimiser's and the benchmark's inner loop). When it
/// throws, `out` is unspecified (overwrite it with a successful call before using it).
void half_car_state_space(const VehicleParameters& p, const BranchOperator& branch_A,
                          const BranchOperator& branch_B, StateSpace& out);

}  // namespace hisnet::runtime
