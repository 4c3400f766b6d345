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

#include <optional>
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

/// The same with a candidate written as a netlist with exactly one port (any topology): the
/// port's first node goes to the site's first node, its second to the site's second, every
/// other node becomes `<site>_<node>`; parameters are the candidate's parameter names plus the
/// suffix; values written in the candidate stay as its elements' values. TopologyError unless
/// the candidate has exactly one port; otherwise the errors of the SpNetwork overload.
Netlist place_candidate(const Netlist& host, const std::vector<std::string>& sites,
                        const Netlist& candidate, const PlacementOptions& options = {});

/// The mirror of a host element in the other pipeline by the naming rule X_A... <-> X_B...: the
/// letter right after the name's first '_' swapped between A and B (R_Aa <-> R_Ba,
/// R_Au <-> R_Bu, R_Al <-> R_Bl, C_A <-> C_B). std::nullopt for a name without that form.
std::optional<std::string> mirror_element_name(std::string_view element);

/// How `--replace` places a candidate (issue 13).
struct SitePlacementOptions {
  /// Mirrored (the default; the HIS is symmetric): every listed element and its mirror
  /// (mirror_element_name) are sites, and all sites share one set of candidate parameters (one
  /// set of design variables). Not mirrored: only the listed elements are sites, and each site
  /// has parameters of its own, `<candidate parameter><suffix>@<site>` (e.g. R1@R_Au).
  bool mirror = true;
  /// Mirrored only. True (the default): all sites share one set of parameters. False: each
  /// site and its mirror share a set of their own, `<parameter><suffix>@<pair>`, the pair named
  /// by whichever of the two comes first in the host (R_Au, R_Al listed: R@R_Au at R_Au and
  /// R_Bu, R@R_Al at R_Al and R_Bl), so that two sites of one pipeline are designed apart.
  bool one_set = true;
  std::string parameter_suffix;  ///< as PlacementOptions::parameter_suffix
};

/// A candidate placed at sites: the resulting netlist and what is a design variable in it.
struct SitePlacement {
  Netlist netlist;
  /// Every site (mirrored: the listed elements and their mirrors) in the host's element order,
  /// so that the same set of sites gives the same netlist however it was listed.
  std::vector<std::string> sites;
  /// The candidate's parameters in the netlist (the design variables), in canonical order
  /// (Netlist::parameter_names()'s); every other parameter of the netlist is the host's.
  std::vector<std::string> design_parameters;
  bool mirrored = true;
};

/// The sites of `listed` under mirroring: the listed elements, then each one's mirror unless it
/// is listed too (listing both is the same placement). ValueError for an element the host does
/// not have or one listed twice, and for an element without a mirror in the host ("... has no
/// mirror R_Bx in <host>; list the elements of each pipeline and place them without
/// mirroring (the no-mirror option)").
std::vector<std::string> mirrored_sites(const Netlist& host,
                                        const std::vector<std::string>& listed);

/// Places `candidate` at the sites of `listed` (see SitePlacementOptions); the errors of
/// mirrored_sites and place_candidate.
SitePlacement place_at_sites(const Netlist& host, const std::vector<std::string>& listed,
                             const SpNetwork& candidate, const SitePlacementOptions& options = {});
/// The same for a one-port candidate netlist.
SitePlacement place_at_sites(const Netlist& host, const std::vector<std::string>& listed,
                             const Netlist& candidate, const SitePlacementOptions& options = {});

/// The family context of the sites: SeriesCompliance when every site has a node that joins it
/// only to one compliance (no port there), as R_Aa to C_A; Standalone otherwise. Throws
/// ValueError for an unknown site.
FamilyContext family_context_of_sites(const Netlist& host, const std::vector<std::string>& sites);

}  // namespace hisnet
