#pragma once
/// \file
/// `--host FILE [--replace SITES] [--no-mirror] [--port-model]` of `tf`, `ss`, `simulate` and
/// `design` (issue 13; docs/DESIGN.md "Any location: hosts, pipelines, placements"): which host
/// netlist the HIS is, and where in it the candidate sits. Without --host the candidate is at
/// the accumulator inlet of the shipped host (the branch path, runtime/vehicle/
/// half_car_model.h). With it the model is a port model (runtime/vehicle/half_car_port_model.h)
/// built from the host's pipelines, except that the shipped host's accumulator inlet
/// (R_Aa,R_Ba of specs/hosts/his_single_axle.net) keeps the branch path unless --port-model
/// asks for the general one.

#include <optional>
#include <string>
#include <vector>

#include "cli/network_model_argument.h"
#include "network/netlist.h"
#include "network/sp_network.h"
#include "runtime/models/network_model.h"

namespace CLI {
class App;
}

namespace hisnet::cli {

struct HostPlacement {
  std::string host;         ///< host netlist file; empty: the shipped host, branch path
  std::string replace;      ///< the sites, e.g. "R_Au,R_Al"; empty: the host as it is
  bool mirror = true;       ///< place each site's mirror too (X_A.. <-> X_B..), sharing values
  bool port_model = false;  ///< the general path even where the branch path applies
  /// Mirrored sites: one set of element values for all (false: one per mirrored pair,
  /// R@R_Au at R_Au and R_Bu, R@R_Al at R_Al and R_Bl; --values-per-site).
  bool one_set = true;

  bool given() const { return !host.empty(); }
  /// The sites parsed from `replace` (ValueError naming --replace for an empty item).
  std::vector<std::string> sites() const;
  /// True when a host is given and it is the shipped case-study host (the same netlist, whatever
  /// the file's comments and layout).
  bool is_shipped_host() const;
  /// True when the host is the shipped case-study host and the (mirrored) sites are R_Aa,R_Ba:
  /// the branch path computes exactly this model.
  bool is_accumulator_inlet_of_shipped_host() const;
  /// True when a host is given and its ports are the full car's corner chambers (issue 17,
  /// docs/MODEL.md §3.9). Reads the host; throws its errors (file:line, host_pipelines()).
  bool is_full_car_host() const;
  /// True when the command must build a port model (a host is given and the branch path does
  /// not apply or --port-model asks).
  bool needs_port_model() const {
    return given() && (port_model || !is_accumulator_inlet_of_shipped_host());
  }
  /// Checks the combination: --replace, --no-mirror and --port-model need --host; reads the
  /// host (file:line errors) and checks every site exists and has its mirror.
  void validate() const;
};

/// Adds --host, --replace, --no-mirror, --values-per-site and --port-model to `command`.
void add_host_placement_options(CLI::App& command, HostPlacement& placement);

/// The host netlist of a placement (read once, with file:line errors).
Netlist read_host(const HostPlacement& placement);

/// The model of a `--network` argument under a placement: model_for_network_argument's when no
/// port model is needed; else the candidate (a built-in id, an expression or a one-port netlist
/// file) at the placement's sites, or, without --replace, the host itself (then `network` must
/// be the default "R"). Validates the placement first.
/// `full_car`: the command is the full car's (hisnet full-car), which takes full-car hosts only;
/// the others (tf, ss, simulate) take half-car hosts only. The wrong car's host is refused by
/// name before anything is compiled.
NetworkModelArgument model_for_placement(const std::string& network, const HostPlacement& placement,
                                         bool full_car = false);

/// The port model of `candidate` at the placement's sites of its host (or of the host itself
/// when the placement has no sites and `candidate` is null): derived, compiled and cached on
/// demand (codegen/models/port_model.h). `id` names the model in reports. Throws a UserError
/// in a build without the symbolic layer.
runtime::NetworkModel port_network_model(const HostPlacement& placement, const SpNetwork* candidate,
                                         const std::string& id);
/// The same with a one-port candidate netlist.
runtime::NetworkModel port_network_model(const HostPlacement& placement, const Netlist& candidate,
                                         const std::string& id);

}  // namespace hisnet::cli
