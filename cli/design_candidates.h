#pragma once
/// \file
/// The candidates of a `hisnet design` request: the models of an enumeration (checked-in for
/// R=1,I=1,C=1, compiled on demand otherwise) or of the networks given with --network, and
/// the limit lattice that links each candidate to the simpler candidates it contains.

#include <vector>

#include "cli/design_request.h"
#include "study/design_study.h"

namespace hisnet::cli {

/// The request's candidates (the enumeration, filtered by --only, or the --network models).
/// Throws ValueError naming the option (too many candidates, an unknown id, a duplicate).
std::vector<study::DesignCandidate> candidate_models(const DesignRequest& f);

/// The limit lattice of the candidates (enumeration/limit_lattice.h): each candidate is linked
/// to the simpler candidates it contains as a limit. Netlists (not series-parallel) get no links.
void attach_limits(std::vector<study::DesignCandidate>& candidates);

}  // namespace hisnet::cli
