#pragma once
/// \file
/// Models for any network: the checked-in evaluators when generated/ has the network, otherwise
/// its branch evaluator (and, when its degrees exceed the checked-in host's, a host of the
/// needed degrees) generated here, compiled with the system C++ compiler and loaded
/// (runtime/jit, cached on disk by content hash). One host serves every candidate, so a new
/// candidate costs one small compile; a cache hit costs a dlopen.

#include <string>

#include "network/netlist.h"
#include "network/sp_network.h"
#include "runtime/jit/compiled_library.h"
#include "runtime/models/network_model.h"

namespace hisnet::codegen {

struct ModelCompilerOptions {
  runtime::jit::JitOptions jit;
  /// Never use the checked-in evaluators (tests and benchmarks of the compile path).
  bool force_compile = false;
};

/// The model of `network` in place of the accumulator-inlet resistance. `id` names it in
/// reports. Throws hisnet::InternalError with the compiler's message when compiling fails.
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

/// The model for command-line text: "benchmark" or "R" (the benchmark, R = R_a), a checked-in
/// id ("N12"), or any series-parallel expression.
runtime::NetworkModel model_for_text(const std::string& text,
                                     const ModelCompilerOptions& options = {});

/// Source of a host evaluator for the given branch degrees (the host's extern "C" symbols are
/// hisnet_host_p<P>q<Q>_tf and _layout).
std::string host_source(int deg_p, int deg_q);

}  // namespace hisnet::codegen
