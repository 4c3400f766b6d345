#include "cli/design_candidates.h"

#include <algorithm>
#include <iostream>
#include <set>

#include <fmt/format.h>

#include "cli/host_placement.h"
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
  if (f.elements_given || !f.only.empty()) {
    throw ValueError(
        "--network names the candidates itself; it cannot be combined with --elements or --only");
  }
  std::vector<study::DesignCandidate> out;
  for (const auto& arg : f.networks) {
    NetworkModelArgument m =
        model_for_placement(arg, f.placement(), f.options.full_car.has_value());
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

// The models a sweep needs and the cache lacks, compiled in batch libraries first
// (codegen/models/batch_compile.h: a few compiler runs instead of one per network), so that
// each model() below is a cache hit.
void precompile(const std::vector<EnumeratedNetwork>& chosen, const Complexity& content,
                bool quiet) {
  if (!can_compile_models() || content == Complexity{1, 1, 1}) return;  // R=1,I=1,C=1: built in
  std::vector<SpNetwork> networks;
  for (const EnumeratedNetwork& e : chosen) networks.push_back(e.network);
  PrecompileSummary s;
  try {
    s = precompile_models(networks, 0, 0, [&](std::size_t done, std::size_t total) {
      if (quiet || done > 0) return;
      std::cerr << "compiling the models of " << content.to_string() << ": " << total
                << " not cached yet, in batch libraries (cached on disk after this run)...\n";
    });
  } catch (const InternalError& e) {
    // A batch the compiler failed on: its models are compiled one by one below, and a model
    // that still fails becomes an unavailable candidate.
    std::cerr << "hisnet design: a batch compile failed; the models it lacks are compiled one by "
                 "one: "
              << e.what() << "\n";
    return;
  }
  if (!quiet && s.compiled > 0) {
    std::cerr << fmt::format(
        "compiled {} models in {} librar{} ({:.1f} s deriving, {:.1f} s compiling)\n", s.compiled,
        s.libraries, s.libraries == 1 ? "y" : "ies", s.derive_seconds, s.compile_seconds);
  }
}

}  // namespace

namespace {

// The sites as placed: mirrored (the listed elements and their mirrors) or as listed.
std::vector<std::string> mirrored_or_listed_sites(const HostPlacement& p) {
  return p.mirror ? mirrored_sites(read_host(p), p.sites()) : p.sites();
}

// The model of an enumerated candidate, or, when it cannot be built (the JIT's compiler or the
// derivation failed: an InternalError), a stand-in (its text from `expr()`, called only then) that
// the study reports failed with the reason and retries on the next run
// (runtime::NetworkModel::unavailable). A bad request (a UserError) still ends the command. `expr`
// is the text the model would have had; the stand-in's parameters are the network's element names
// and C_A, as a branch model's (a port model's may differ: without a model there is no other source
// for them).
template <class Build, class Text>
runtime::NetworkModel model_or_unavailable(const EnumeratedNetwork& e, Text&& expr, Build&& build) {
  try {
    return build();
  } catch (const InternalError& error) {
    std::vector<std::string> parameters = e.network.element_names();
    parameters.push_back("C_A");
    return runtime::NetworkModel::unavailable(e.id, expr(), std::move(parameters), error.what());
  }
}

// The port model's text (codegen/models/port_model.h): "<candidate> at <sites> of <host>".
std::string port_model_text(const HostPlacement& placement, const SpNetwork& candidate) {
  std::string sites;
  for (const auto& s : mirrored_or_listed_sites(placement)) sites += (sites.empty() ? "" : ",") + s;
  return candidate.to_string() + " at " + sites + " of " + read_host(placement).source();
}

}  // namespace

std::vector<EnumeratedNetwork> chosen_networks(const DesignRequest& f) {
  if (!f.networks.empty()) return {};
  const Complexity content = parse_complexity(f.elements, "--elements");
  const HostPlacement placement = f.placement();
  const bool ports = placement.needs_port_model();
  EnumerationOptions eo;
  // At the accumulator inlet the candidate is in series with C_A; elsewhere the sites decide.
  eo.families =
      ports ? family_context_of_sites(read_host(placement), mirrored_or_listed_sites(placement))
            : FamilyContext::SeriesCompliance;
  eo.limit = f.max_candidates;
  const std::uint64_t count = count_networks(content, eo.mode, eo.labelled);
  if (count > f.max_candidates) {
    throw ValueError("--elements " + f.elements + " has " + std::to_string(count) +
                     " candidate networks; hisnet design optimises at most " +
                     std::to_string(f.max_candidates) +
                     " in one run (raise it with --max-candidates " + std::to_string(count) + ")");
  }
  auto list = list_networks(content, eo);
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
  if (only.empty()) return list;
  std::vector<EnumeratedNetwork> chosen;
  for (auto& e : list) {
    if (std::find(only.begin(), only.end(), e.id) != only.end()) chosen.push_back(std::move(e));
  }
  return chosen;
}

namespace {

// The one resistance every (mirrored) site holds, with the same parameter and value, or null.
const NetlistElement* uniform_resistance(const Netlist& host,
                                         const std::vector<std::string>& sites) {
  const NetlistElement* first = sites.empty() ? nullptr : host.find_element(sites.front());
  if (first == nullptr || first->kind != ElementKind::Resistance) return nullptr;
  for (const auto& site : sites) {
    const NetlistElement* e = host.find_element(site);
    if (e == nullptr || e->kind != ElementKind::Resistance || e->parameter != first->parameter ||
        e->value != first->value)
      return nullptr;
  }
  return first;
}

}  // namespace

runtime::NetworkModel benchmark_model(const DesignRequest& f) {
  HostPlacement placement = f.placement();
  if (!placement.given() || placement.is_shipped_host())
    return runtime::NetworkModel::find_builtin("benchmark");
  const Netlist host = read_host(placement);
  // Mirrored sites that all hold one resistance (R_a at both accumulator inlets, say): the
  // benchmark is R there at that value, and the optimised benchmark frees it with C_A, as the
  // shipped benchmark frees R_a and C_A.
  if (!placement.replace.empty() && placement.mirror) {
    if (const NetlistElement* r = uniform_resistance(host, mirrored_or_listed_sites(placement))) {
      HostPlacement at = placement;
      at.one_set = true;
      const SpNetwork resistance = parse_sp_network("R", "benchmark");
      runtime::NetworkModel m = port_network_model(at, &resistance, "benchmark");
      try {
        if (r->value)
          m.set_element_defaults({{"R", *r->value}});
        else
          m.set_vehicle_defaults({{"R", r->parameter}});
        return m;
      } catch (const ValueError&) {
        // The site's parameter is not a vehicle parameter: the host as written below.
      }
    }
  }
  placement.replace.clear();  // the host itself; its optimised benchmark frees what it leaves free
  placement.mirror = placement.one_set = true;
  return port_network_model(placement, nullptr, "benchmark");
}

std::vector<study::DesignCandidate> candidate_models(const DesignRequest& f) {
  if (!f.networks.empty()) return given_models(f);
  const std::vector<EnumeratedNetwork> chosen = chosen_networks(f);
  const HostPlacement placement = f.placement();
  const bool ports = placement.needs_port_model();
  // Port models are compiled one by one below; the batches are the branch models'.
  if (!ports) precompile(chosen, parse_complexity(f.elements, "--elements"), f.json);
  std::vector<study::DesignCandidate> out;
  for (const EnumeratedNetwork& e : chosen) {
    if (ports) {
      // A port model per candidate; no family sharing (a family member realises its
      // representative's branch operator, which a port model does not have).
      out.push_back({model_or_unavailable(
                         e, [&] { return port_model_text(placement, e.network); },
                         [&] { return port_network_model(placement, &e.network, e.id); }),
                     e.id,
                     "",
                     {}});
      continue;
    }
    // The report id is the enumeration id (a built-in model, found by structure, keeps its
    // own id).
    out.push_back({model_or_unavailable(
                       e, [&] { return e.network.to_string(); },
                       [&] { return model_provider().model(e.network, e.id); }),
                   e.id,
                   e.family_id,
                   {}});
  }
  return out;
}

// The limit lattice of the candidates (enumeration/limit_lattice.h): each candidate is linked to
// the simpler candidates it contains as a limit. Netlists (not series-parallel) get no links.
void attach_limits(std::vector<study::DesignCandidate>& candidates) {
  std::vector<SpNetwork> nets;
  std::vector<std::size_t> index;  // nets[k] is candidates[index[k]]
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const runtime::NetworkModel& m = candidates[i].model;
    std::string text = m.expr();
    if (!m.is_available() && text.find(" at ") != std::string::npos) {
      // A port model's stand-in: whether the real model would be linked depends on its
      // parameters, which the stand-in does not know, so it gets no links (every rank of an MPI
      // study must build the same links).
      continue;
    }
    if (m.is_port_model()) {
      // "<candidate> at <sites> of <host>" (codegen/models/port_model.h). Limits map element
      // names, which only a mirrored placement keeps (without mirroring they are R1@R_Au ..).
      if (m.parameters().end() !=
          std::find_if(m.parameters().begin(), m.parameters().end(),
                       [](const std::string& p) { return p.find('@') != std::string::npos; })) {
        continue;
      }
      text = text.substr(0, text.find(" at "));
    }
    try {
      nets.push_back(parse_sp_network(text));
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
