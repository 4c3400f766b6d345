#pragma once
/// \file
/// Models for any network, as one-call conveniences over codegen::CompiledModels
/// (codegen/models/compiled_models.h, a runtime::ModelProvider): the built-ins of generated/
/// when they have the network (matched by structure), else the on-disk cache by structure, else
/// generated, compiled with the system C++ compiler and loaded (runtime/jit).

#include <string>

#include "codegen/models/compiled_models.h"
#include "network/netlist.h"
#include "network/sp_network.h"
#include "runtime/models/network_model.h"

namespace hisnet::codegen {

/// The model of `network` in place of the accumulator-inlet resistance. `id` names it in
/// reports (a built-in keeps its own id). Throws hisnet::InternalError with the compiler's
/// message when compiling fails.
runtime::NetworkModel model_for_network(const SpNetwork& network, const std::string& id,
                                        const ModelCompilerOptions& options = {});

/// The model of a two-terminal network written as a netlist with exactly one port (any
/// topology, bridges included) in place of the accumulator-inlet resistance: Z_N = Z_11 by nodal
/// analysis (codegen/models/netlist_branch.h). expr() is "netlist <source>"; the values written
/// in the netlist are the model's element defaults (bind() uses them unless the caller sets
/// others). Compiled on demand, cached by the netlist's structure (its canonical text without
/// the values). Throws the errors of netlist_branch_impedance, or hisnet::InternalError when
/// compiling fails.
runtime::NetworkModel model_for_netlist(const Netlist& netlist, const std::string& id,
                                        const ModelCompilerOptions& options = {});

/// The model for command-line text (runtime::model_for_text over CompiledModels): "benchmark"
/// or "R" (the benchmark, R = R_a), a checked-in id ("N12"), or any series-parallel expression.
runtime::NetworkModel model_for_text(const std::string& text,
                                     const ModelCompilerOptions& options = {});

}  // namespace hisnet::codegen
