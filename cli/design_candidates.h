#pragma once
/// \file
/// The candidates of a `hisnet design` request: the models of an enumeration (checked-in for
/// R=1,I=1,C=1, compiled on demand otherwise) or of the networks given with --network, and
/// the limit lattice that links each candidate to the simpler candidates it contains.

#include <vector>

#include "cli/design_request.h"
#include "enumeration/catalogue.h"
#include "study/design_study.h"

namespace hisnet::cli {

/// The request's candidates (the enumeration, filtered by --only, or the --network models).
/// Models the cache lacks are compiled first in batch libraries (codegen/models/
/// batch_compile.h). Throws ValueError naming the option (too many candidates, an unknown id, a
/// duplicate).
std::vector<study::DesignCandidate> candidate_models(const DesignRequest& f);

/// The study's benchmark (docs/DESIGN.md, "Any location"): the shipped benchmark (R_a + C_A at
/// the accumulator inlet of the shipped host) without --host or with the shipped host. With a
/// host of the user's own, that host as written (port models, compiled on demand): when the
/// mirrored sites all hold one resistance, R at the sites with the host's value (its optimised
/// benchmark frees R and C_A, as the shipped one frees R_a and C_A); otherwise the host itself
/// (its optimised benchmark frees what the host leaves free, C_A).
runtime::NetworkModel benchmark_model(const DesignRequest& f);

/// The enumerated networks of the request (filtered by --only), without their models; empty
/// for a --network request. Throws as candidate_models.
std::vector<EnumeratedNetwork> chosen_networks(const DesignRequest& f);

/// The limit lattice of the candidates (enumeration/limit_lattice.h): each candidate is linked
/// to the simpler candidates it contains as a limit. Netlists (not series-parallel) get no links.
void attach_limits(std::vector<study::DesignCandidate>& candidates);

}  // namespace hisnet::cli
