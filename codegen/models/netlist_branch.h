#pragma once
/// \file
/// The branch evaluator of any two-terminal network written as a netlist (bridges included, not
/// only series-parallel expressions) in place of the accumulator-inlet resistance of each
/// pipeline (docs/MODEL.md §3.2): Z_N = Z_11 of the netlist's one port by nodal analysis, and the
/// branch operator G = s Z_N + 1/C_A (docs/MODEL.md §3.4), the same evaluator shape as
/// branch_function's for a series-parallel candidate.

#include <string>

#include "codegen/emitter.h"
#include "codegen/models/model_generator.h"
#include "network/netlist.h"
#include "symbolic/half_car.h"
#include "symbolic/rational_function.h"
#include "symbolic/symbol_table.h"

namespace hisnet::codegen {

/// Z_N(s) of a branch netlist: Z_11 of its only port, every parameter a symbol of `symbols`.
/// Throws TopologyError unless the netlist has exactly one port ("a branch network needs
/// exactly one port; FILE has 3: A1, A2, B1"), ValueError when a parameter is named C_A (the
/// model adds the accumulator C_A in series itself), SingularNetworkError (file:line) when the
/// port has no impedance.
symbolic::RationalFunction netlist_branch_impedance(const Netlist& netlist,
                                                    symbolic::SymbolTable& symbols);

/// G = s Z_N + 1/C_A of a branch netlist in lowest terms (same errors).
symbolic::BranchOperator netlist_branch_operator(const Netlist& netlist,
                                                 symbolic::SymbolTable& symbols);

/// G of a branch netlist derived once (same errors), with its inputs netlist.parameter_names()
/// then C_A; lower it with branch_function(name, derivation, ...) (codegen/models/
/// model_generator.h).
BranchDerivation derive_netlist_branch(const Netlist& netlist);

/// Branch evaluator of a branch netlist: inputs = netlist.parameter_names() (canonical order)
/// then C_A; outputs = P0..P<deg_p>, Q0..Q<deg_q> of G. Throws ValueError naming the degrees G
/// needs when they exceed the host's deg_p/deg_q (model_for_netlist compiles a larger host).
/// The function carries its exact Jacobian with respect to every input (GiNaC's derivatives of
/// the coefficients, lowered like the values).
EvaluatorFunction netlist_branch_function(const std::string& name, const Netlist& netlist,
                                          int deg_p, int deg_q);

}  // namespace hisnet::codegen
