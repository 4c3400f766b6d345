#pragma once
/// \file
/// The mechanical part of the half-car state space in closed form (GiNaC): the matrices of
/// symbolic/half_car_state_space_derivation.h as expressions in the host parameters (m_s ... R_l,
/// A_u, A_l) and the branches' polynomial parts A_g0, A_g1, A_g2, B_g0, B_g1, B_g2 (docs/MODEL.md
/// §3.4). The generated evaluator generated/half_car_state_space.cpp comes from the same
/// derivation; the equivalence tests evaluate both at random points.

#include <ginac/ginac.h>

#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

struct HalfCarStateSpaceClosedForm {
  GiNaC::matrix A{8, 8}, B{8, 3}, C{9, 8}, D{9, 3}, D1{9, 3};
  GiNaC::matrix xi{2, 4};        ///< ξ_X = xi(X, :) q
  GiNaC::matrix coupling{2, 4};  ///< v' gains coupling(X, :)ᵀ p_sp,X
  GiNaC::matrix output{2, 9};    ///< y gains output(X, :)ᵀ p_sp,X
};

/// Rational expressions (not normalised: shared sub-expressions stay shared).
HalfCarStateSpaceClosedForm derive_half_car_state_space(SymbolTable& symbols);

}  // namespace hisnet::symbolic
