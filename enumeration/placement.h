#pragma once
/// \file
/// Placing a candidate network into a host netlist in place of named host elements (the
/// "sites", e.g. R_Aa and R_Ba of docs/MODEL.md §3.2, so that Z_b = Z_N + 1/(C_A s)).
///
/// At every site the host element is removed and the candidate's elements are inserted between
/// its two nodes: the candidate's terminal p goes to the site's first node and its reference
/// terminal to the second; internal nodes become `<site>_n1`, `<site>_n2`, ... Element names
/// are `<candidate element>_<site>` (`I_R_Aa`, `R1_R_Ba`), so they still start with the kind
/// letter. Parameters are the candidate's element names plus an optional suffix (`I`, `R`,
/// `C`, or `I_N` with suffix `_N`) and are shared by all sites, which keeps pipelines A and B
/// symmetric.

#include <string>
#include <string_view>
#include <vector>

#include "enumeration/family.h"
#include "network/netlist.h"
#include "network/sp_network.h"

namespace hisnet {

struct PlacementOptions {
  /// Appended to every candidate parameter name to avoid a clash with host parameters.
  std::string parameter_suffix;
};

/// Splits "R_Aa,R_Ba" (spaces allowed). ParseError for an empty item.
std::vector<std::string> parse_element_list(std::string_view text,
                                            const std::string& source = "--replace");

/// The host with `candidate` at every site. Errors (ValueError): no sites, a site named twice,
/// a site the host does not have (the message lists the host's elements), a candidate parameter
/// equal to a host parameter that remains; TopologyError when a new element or node name is
/// already used by the host.
Netlist place_candidate(const Netlist& host, const std::vector<std::string>& sites,
                        const SpNetwork& candidate, const PlacementOptions& options = {});

/// The family context of the sites: SeriesCompliance when every site has a node that joins it
/// only to one compliance (no port there), as R_Aa to C_A; Standalone otherwise. Throws
/// ValueError for an unknown site.
FamilyContext family_context_of_sites(const Netlist& host, const std::vector<std::string>& sites);

}  // namespace hisnet
