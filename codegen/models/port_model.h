#pragma once
/// \file
/// Port models on demand (issue 13; docs/DESIGN.md "Any location: hosts, pipelines,
/// placements"): a host netlist, the elements to replace and a candidate become a
/// runtime::PortNetworkModel. The candidate is placed (enumeration/placement.h, mirrored by
/// default), then, stopping at the first answer:
///   1. the on-disk cache by structure (codegen/models/model_cache.h, key port_structure_key of
///      the placed netlist): the evaluator source an earlier run emitted, loaded through
///      runtime/jit's content-hash cache; no GiNaC;
///   2. GiNaC: every pipeline's H = s Z derived once (codegen/models/port_generator.h), emitted,
///      compiled with the system C++ compiler, loaded and recorded.
/// One shared library per placed netlist, i.e. per (host structure, placement, candidate
/// structure); values never enter the key.

#include <string>
#include <vector>

#include "codegen/models/compiled_models.h"
#include "enumeration/placement.h"
#include "network/netlist.h"
#include "network/sp_network.h"
#include "runtime/models/port_network_model.h"

namespace hisnet::codegen {

struct PortModelOptions {
  runtime::jit::JitOptions jit;
  SitePlacementOptions placement;  ///< mirrored by default
  std::string id;                  ///< the model's id; empty: its expr()
};

/// The model of `host` with `candidate` in place of the elements `replace` (and, mirrored, their
/// mirrors). expr() "<candidate> at <sites> of <host source>". Throws the placement's and
/// host_pipelines()'s errors, or hisnet::InternalError with the compiler's message.
runtime::PortNetworkModel port_model(const Netlist& host, const std::vector<std::string>& replace,
                                     const SpNetwork& candidate,
                                     const PortModelOptions& options = {});
/// The same with a one-port candidate netlist (any topology); its values are defaults.
runtime::PortNetworkModel port_model(const Netlist& host, const std::vector<std::string>& replace,
                                     const Netlist& candidate,
                                     const PortModelOptions& options = {});
/// The host itself, nothing replaced: every parameter is the host's.
runtime::PortNetworkModel port_model(const Netlist& host, const PortModelOptions& options = {});

/// The model of a placement already made (the three above end here); `expr` as expr().
runtime::PortNetworkModel port_model(const SitePlacement& placement, const std::string& expr,
                                     const PortModelOptions& options = {});

}  // namespace hisnet::codegen
