#include "cli/design_candidates.h"

#include "cli/model_provider.h"

#include <algorithm>
#include <iostream>
#include <set>

#include "cli/model_provider.h"
#include "cli/network_model_argument.h"
#include "enumeration/catalogue.h"
#include "enumeration/complexity.h"
#include "enumeration/limit_lattice.h"
#include "enumeration/placement.h"
#include "network/errors.h"
#include "runtime/models/network_model.h"

// The candidate factory of `hisnet design`, moved verbatim from cli/design_command.cpp (their
// parameter is now the DesignRequest, which has the fields DesignFlags had).

namespace hisnet::cli {

namespace {

// --network NET (repeatable): ids, expressions or one-port netlist files, each in place of the
// accumulator-inlet resistance; report ids are the models' ids (N12, the canonical expression,
// the netlist file's stem) and must be unique.
std::vector<study::DesignCandidate> given_models(const DesignRequest& f) {
  if (f.elements_given || !f.only.empty() || !f.host.empty()) {
    throw ValueError(
        "--network names the candidates itself; it cannot be combined with --elements, --only "
        "or --host");
  }
  std::vector<study::DesignCandidate> out;
  for (const auto& arg : f.networks) {
    NetworkModelArgument m = model_for_network_argument(arg);
    const std::string id = m.model.id();
    if (id == "benchmark" || id == "optimised_benchmark") {
      throw ValueError("--network " + arg +
                       ": the benchmark is always in the study; give candidate networks");
    }
    for (const auto& c : out) {
      if (c.report_id() == id) {
        throw ValueError("--network " + arg + ": the id '" + id +
                         "' is given twice (netlist files are named by their file name)");
      }
    }
    out.push_back({std::move(m.model), id, "", {}});
  }
  return out;
}

}  // namespace

std::vector<study::DesignCandidate> candidate_models(const DesignRequest& f) {
  if (!f.networks.empty()) return given_models(f);
  const Complexity content = parse_complexity(f.elements, "--elements");
  EnumerationOptions eo;
  eo.families = FamilyContext::SeriesCompliance;  // the candidate is in series with C_A
  eo.limit = f.max_candidates;
  const std::uint64_t count = count_networks(content, eo.mode, eo.labelled);
  if (count > f.max_candidates) {
    throw ValueError("--elements " + f.elements + " has " + std::to_string(count) +
                     " candidate networks; hisnet design optimises at most " +
                     std::to_string(f.max_candidates) +
                     " in one run (raise it with --max-candidates " + std::to_string(count) + ")");
  }
  const auto list = list_networks(content, eo);
  std::vector<std::string> only;
  if (!f.only.empty()) only = parse_element_list(f.only, "--only");
  std::set<std::string> seen;
  for (const auto& id : only) {
    if (!seen.insert(id).second) {
      throw ValueError("--only " + f.only + ": '" + id + "' is given twice; give each id once");
    }
    const bool known = std::any_of(list.begin(), list.end(),
                                   [&](const EnumeratedNetwork& e) { return e.id == id; });
    if (!known) {
      throw ValueError("--only " + f.only + ": '" + id + "' is not a candidate of " +
                       content.to_string() + " (ids N1..N" + std::to_string(list.size()) + ")");
    }
  }
  const bool checked_in = content == Complexity{1, 1, 1};
  std::vector<study::DesignCandidate> out;
  int compiled = 0;
  for (const auto& e : list) {
    if (!only.empty() && std::find(only.begin(), only.end(), e.id) == only.end()) continue;
    if (!checked_in && can_compile_models() && compiled++ == 0 && !f.json) {
      std::cerr << "compiling the models of " << content.to_string()
                << " (cached on disk after the first run)...\n";
    }
    // The report id is the enumeration id (a built-in model, found by structure, keeps its
    // own id).
    out.push_back({model_provider().model(e.network, e.id), e.id, e.family_id, {}});
  }
  return out;
}

// The limit lattice of the candidates (enumeration/limit_lattice.h): each candidate is linked to
// the simpler candidates it contains as a limit. Netlists (not series-parallel) get no links.
void attach_limits(std::vector<study::DesignCandidate>& candidates) {
  std::vector<SpNetwork> nets;
  std::vector<std::size_t> index;  // nets[k] is candidates[index[k]]
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    try {
      nets.push_back(parse_sp_network(candidates[i].model.expr()));
      index.push_back(i);
    } catch (const Error&) {
      // a netlist's structure is not a series-parallel expression
    }
  }
  const auto lattice = limit_lattice(nets);
  for (std::size_t k = 0; k < nets.size(); ++k) {
    for (const LimitEdge& e : lattice[k]) {
      candidates[index[k]].limits.push_back(
          {index[e.target], e.element, e.to == ValueLimit::Infinity, e.names});
    }
  }
}

}  // namespace hisnet::cli
