#include "cli/design_request.h"

#include <algorithm>

#include "cli/network_input.h"
#include "enumeration/complexity.h"
#include "enumeration/placement.h"
#include "hisnet_design_generated/case_study_host.h"
#include "network/errors.h"
#include "network/netlist.h"
#include "runtime/models/network_model.h"

namespace hisnet::cli {

namespace {

// A --network argument the physical stage cannot realise: a netlist file (the stage builds
// series-parallel networks of parts). Built-in ids win over files, as in
// model_for_network_argument.
bool names_netlist(const std::string& argument) {
  if (argument == "benchmark" || argument == "R") return false;
  for (const auto& m : runtime::NetworkModel::builtin()) {
    if (m.id() == argument) return false;
  }
  return names_netlist_file(argument);
}

void validate_physical_stage(const DesignRequest& r) {
  if (!r.physical.enabled) return;
  r.names.check([&] { r.physical.options.validate(); }, "physical.");
  r.physical.params.validate();
  for (const auto& arg : r.networks) {
    if (names_netlist(arg)) {
      throw ValueError(
          "--physical: the physical stage realises series-parallel networks (parts "
          "in series and parallel); --network " +
          arg + " is a netlist");
    }
  }
}

}  // namespace

void DesignRequest::validate() const {
  names.check([&] { options.validate(); });
  settings.vehicle.validate();
  if (!settings.element_values.empty()) {
    const auto& name = settings.element_values.begin()->first;
    throw ValueError("--set " + name +
                     ": not a vehicle parameter; hisnet design optimises the "
                     "element values (change their ranges with --bound " +
                     name + "=LO:HI)");
  }
  if (!host.empty() || !replace.empty()) {
    if (host.empty() || replace.empty()) {
      throw ValueError(
          "--host and --replace go together (e.g. --host "
          "specs/hosts/his_single_axle.net --replace R_Aa,R_Ba)");
    }
    validate_placement();
  }
  if (networks.empty()) (void)parse_complexity(elements, "--elements");
  if (max_candidates < 1 || max_candidates > kMaxMaxCandidates) {
    throw ValueError("--max-candidates: " + std::to_string(max_candidates) +
                     " is out of range [1, " + std::to_string(kMaxMaxCandidates) + "]");
  }
  validate_physical_stage(*this);
}

// Only the case-study placement is supported: the runtime models are the generated half-car
// host with the candidate in series with C_A at R_Aa and R_Ba.
void DesignRequest::validate_placement() const {
  const Netlist given = Netlist::read_file(host);
  std::vector<std::string> sites = parse_element_list(replace, "--replace");
  const Netlist reference =
      Netlist::parse(kCaseStudyHostNetlist, "specs/hosts/his_single_axle.net");
  for (const auto& s : sites) {
    if (!given.find_element(s)) {
      std::string list;
      for (const auto& e : given.elements()) list += (list.empty() ? "" : ", ") + e.name;
      throw ValueError("--replace " + replace + ": host " + host + " has no element '" + s +
                       "'; its elements are " + list);
    }
  }
  std::sort(sites.begin(), sites.end());
  const std::string supported =
      "hisnet design supports only the case-study placement: the accumulator-inlet resistances "
      "R_Aa,R_Ba of specs/hosts/his_single_axle.net, each in series with its accumulator (C_A, "
      "C_B), with pipelines A and B symmetric";
  if (sites != std::vector<std::string>{"R_Aa", "R_Ba"}) {
    throw ValueError(supported + "; --replace " + replace +
                     " names other sites (use hisnet "
                     "enumerate --host ... --replace ... to study other placements symbolically)");
  }
  if (given.to_text() != reference.to_text()) {
    throw ValueError(supported + "; --host " + host +
                     " is a different netlist (its elements, nodes, ports or values differ from "
                     "the case-study host); set vehicle and HIS values with --vehicle/--set");
  }
}

}  // namespace hisnet::cli
