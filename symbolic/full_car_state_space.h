#pragma once
/// \file
/// The mechanical part of the 7-DOF full car's state space with star pipelines (cross-axle or
/// per-axle, docs/MODEL.md §3.8) in closed form (GiNaC): the matrices of
/// symbolic/full_car_state_space_derivation.h as expressions in the host parameters (m_s ..
/// R_l) and each pipeline's polynomial part A_g0, A_g1, A_g2, B_g0, ... The generated evaluator
/// generated/full_car_state_space.cpp comes from the same derivation; the equivalence tests
/// (tests/models/full_car_state_space_test.cpp) evaluate both at random points.

#include <vector>

#include <ginac/ginac.h>

#include "symbolic/full_car_state_space_derivation.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

struct FullCarStateSpaceClosedForm {
  GiNaC::matrix A{14, 14}, B{14, 6}, C{16, 14}, D{16, 6}, D1{16, 6};
  GiNaC::matrix xi, coupling, output;  ///< P×7, P×7, P×16 (P pipelines)
};

/// Rational expressions (not normalised: shared sub-expressions stay shared).
FullCarStateSpaceClosedForm derive_full_car_state_space(
    SymbolTable& symbols, const std::vector<FullCarStarPipeline>& layout);

}  // namespace hisnet::symbolic
