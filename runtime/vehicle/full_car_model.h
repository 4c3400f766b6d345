#pragma once
/// \file
/// State space of the 7-DOF full car whose HIS is a layout of star pipelines (cross-axle or
/// per-axle, docs/MODEL.md §3.8) with one branch G_X per pipeline, from the generated closed
/// form (generated/full_car_state_space.cpp, docs/MODEL.md §3.10): the full-car form of
/// runtime/vehicle/half_car_model.h. The same model as full_car_port_state_space of
/// cross_axle_pipelines / per_axle_pipelines (runtime/vehicle/full_car_port_model.h), whose
/// mechanical part is assembled numerically; inputs, outputs and the mechanical states are the
/// same, the remainder states are realised per branch (SISO) instead of per k-port.

#include <vector>

#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/full_car_parameters.h"

namespace hisnet::runtime {

/// The star-pipeline layouts the generated closed form covers.
enum class FullCarStarLayout {
  kCrossAxle,  ///< 2 pipelines: A = FL, RL upper + FR, RR lower; B the mirror
  kPerAxle     ///< 4 pipelines: front A, front B, rear A, rear B (the paper's circuit per axle)
};

/// 2 or 4.
int star_pipeline_count(FullCarStarLayout layout);

/// x' = A x + B u, y = C x + D u + D1 u' with u = full_car::kInputNames and y =
/// full_car::kOutputNames; states: the 14 mechanical states, then each pipeline's remainder
/// states (eta_A1.., eta_B1.., ...). Valves R_u at every upper chamber and R_l at every lower
/// one (Pa s/m^3), branches[X] the branch of pipeline X (one per pipeline). Each G_X is split
/// g2 s^2 + g1 s + g0 + r/Q (docs/MODEL.md §3.4): the polynomial part is the generated closed
/// form's input, r/Q a minimal realisation (runtime/vehicle/branch_realisation.h). Throws
/// ParameterError for invalid parameters or valves (name, value, allowed range) and ModelError
/// for a branch count that is not the layout's, an invalid branch ("branch A", ...), or a
/// non-finite result. A branch with a negative s^2 term (g2 < 0, an active network) is assembled
/// numerically instead (full_car_port_state_space, which throws ModelError with the smallest
/// eigenvalue when it makes the mass matrix not positive definite).
StateSpace full_car_state_space(const FullCarParameters& p, double R_u, double R_l,
                                FullCarStarLayout layout,
                                const std::vector<BranchOperator>& branches);

/// The same with one branch G in every pipeline (the design study's candidates).
StateSpace full_car_state_space(const FullCarParameters& p, double R_u, double R_l,
                                FullCarStarLayout layout, const BranchOperator& G);

}  // namespace hisnet::runtime
