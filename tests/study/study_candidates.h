#pragma once
/// \file
/// The R=1,I=1,C=1 candidates of the study tests, with their limit lattice and, optionally,
/// their family marks (candidates in series with C_A).

#include <vector>

#include "enumeration/catalogue.h"
#include "enumeration/limit_lattice.h"
#include "study/design_study.h"

namespace hisnet::study::testing {

inline std::vector<DesignCandidate> standard_candidates(bool with_families) {
  std::vector<DesignCandidate> out;
  std::vector<SpNetwork> nets;
  EnumerationOptions eo;
  if (with_families) eo.families = FamilyContext::SeriesCompliance;
  for (const auto& e : list_networks(Complexity{1, 1, 1}, eo)) {
    out.push_back(
        {runtime::NetworkModel::find_builtin(e.id), e.id, with_families ? e.family_id : "", {}});
    nets.push_back(e.network);
  }
  const auto lattice = limit_lattice(nets);
  for (std::size_t i = 0; i < nets.size(); ++i) {
    for (const auto& e : lattice[i]) {
      out[i].limits.push_back({e.target, e.element, e.to == ValueLimit::Infinity, e.names});
    }
  }
  return out;
}

}  // namespace hisnet::study::testing
