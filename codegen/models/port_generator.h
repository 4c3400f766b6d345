#pragma once
/// \file
/// The pipeline evaluators of a host netlist with its candidates placed (issue 13; docs/DESIGN.md
/// "Any location: hosts, pipelines, placements"). The netlist is split into its pipelines
/// (network/host_pipelines.h); each pipeline's port operator H = s Z over one common
/// denominator is derived once with GiNaC (symbolic/pipeline_operator.h) and lowered, with its
/// exact Jacobian, into straight-line code.
///
/// Every evaluator of one model reads the same inputs: the netlist's parameters in canonical
/// order (Netlist::parameter_names()), so a bound vector serves them all. Functions:
///   pipeline<k> (k = 0, 1, ...): outputs den[0..deg_den], then num_ij[0..deg_num] for every
///     upper-triangular (i <= j, row-major) port pair, zero-padded (runtime::PortOperatorShape);
///     its Jacobian pipeline<k>_jacobian with respect to every input;
///   layout: no inputs; outputs [pipelines, then per pipeline: ports, deg_den, deg_num, the
///     chamber of each port (HostChamber as a number)].

#include <memory>
#include <string>
#include <vector>

#include "codegen/emitter.h"
#include "network/host_pipelines.h"
#include "network/netlist.h"
#include "symbolic/pipeline_operator.h"
#include "symbolic/symbol_table.h"

namespace hisnet::codegen {

/// Every pipeline's H derived once (the GiNaC work; counts one symbolic derivation).
struct PortModelDerivation {
  std::shared_ptr<symbolic::SymbolTable> symbols;
  std::vector<std::string> input_names;  ///< netlist.parameter_names()
  std::vector<HostPipeline> pipelines;
  std::vector<symbolic::PipelineOperator> operators;  ///< one per pipeline
};

/// Derives the port operators of every pipeline of `netlist` (a host, with or without candidates
/// placed). Throws host_pipelines()'s errors, and SingularNetworkError naming the pipeline when
/// its nodal matrix is singular.
PortModelDerivation derive_port_model(const Netlist& netlist,
                                      const symbolic::NodalOptions& options = {});

/// The evaluators of a derivation (see the file comment), in the order pipeline0, pipeline1, ...,
/// layout.
std::vector<EvaluatorFunction> port_functions(const PortModelDerivation& derivation);

/// The structure a port model's code depends on: "ports\n" then the netlist's canonical text
/// without its values (element names, nodes, parameter names, ports). The host's structure, the
/// placement (sites, mirroring, parameter names) and the candidate's structure all show in it.
std::string port_structure_key(const Netlist& netlist);

/// The symbol prefix of a model's library: "hisnet_ports" + the hash of its structure + "_".
std::string port_symbol_prefix(const std::string& structure_key);

/// The translation unit of a model's evaluators (the DO-NOT-EDIT banner of on-demand code, the
/// spec hash of the structure key; byte-identical for the same structure).
std::string port_model_source(const PortModelDerivation& derivation,
                              const std::string& structure_key);

}  // namespace hisnet::codegen
