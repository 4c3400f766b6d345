#pragma once
/// \file
/// Independent numeric assembly of the half-car state space (Eigen, docs/MODEL.md §2, §3.4), the
/// reference for the generated closed form in runtime/vehicle/half_car_model.cpp: same state order
/// and the same branch realisation, so the matrices agree entry by entry.

#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::testing {

runtime::StateSpace numeric_half_car_state_space(const runtime::VehicleParameters& p,
                                                 const runtime::BranchOperator& branch_A,
                                                 const runtime::BranchOperator& branch_B);

}  // namespace hisnet::testing
