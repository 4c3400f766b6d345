#include "cli/design_request.h"

#include <algorithm>

#include "cli/network_input.h"
#include "enumeration/complexity.h"
#include "enumeration/placement.h"
#include "hisnet_design_generated/case_study_host.h"
#include "network/errors.h"
#include "network/netlist.h"
#include "runtime/models/network_model.h"
#include "runtime/vehicle/full_car_parameters.h"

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
  if (options.full_car) {
    if (physical.enabled) {
      throw ValueError(
          "--physical: the physical stage is the half car's; drop it or "
          "--vehicle-model full-car");
    }
    if (host.empty() && (!replace.empty() || !mirror || port_model || !one_set)) {
      throw ValueError(
          "--vehicle-model full-car without --host places the candidates at the full car's "
          "accumulator branches; --replace, --no-mirror, --port-model and --values-per-site "
          "need a full-car host (--host, docs/MODEL.md §3.9)");
    }
  }
  names.check([&] { options.validate(); });
  settings.vehicle.validate();
  // The full car takes its front axle from the vehicle (left and right alike): refused now,
  // naming the pair, before the output folder is touched.
  if (options.full_car) (void)runtime::FullCarParameters::with_front_axle(settings.vehicle);
  if (!settings.element_values.empty()) {
    const auto& name = settings.element_values.begin()->first;
    throw ValueError("--set " + name +
                     ": not a vehicle parameter; hisnet design optimises the "
                     "element values (change their ranges with --bound " +
                     name + "=LO:HI)");
  }
  if (!host.empty() || !replace.empty() || !mirror || port_model || !one_set) {
    validate_placement();
  }
  // The host's car, after the placement's own checks (sites, mirrors): a half-car host on the
  // full car, a full-car host on the half car (docs/MODEL.md §3.9).
  if (!host.empty()) {
    const bool full_car_host = placement().is_full_car_host();
    if (options.full_car && !full_car_host) {
      throw ValueError("--host " + host +
                       ": a half-car host (its ports are the half car's chambers); "
                       "--vehicle-model full-car needs a full-car host, whose ports are the "
                       "corner chambers front_left_upper ... rear_right_lower, e.g. "
                       "specs/hosts/his_cross_axle.net");
    }
    if (!options.full_car && full_car_host) {
      throw ValueError("--host " + host +
                       ": a full-car host (its ports are the corner chambers); only hisnet "
                       "full-car and hisnet design --vehicle-model full-car take it (docs/MODEL.md "
                       "§3.9)");
    }
  }
  if (networks.empty()) (void)parse_complexity(elements, "--elements");
  if (max_candidates < 1 || max_candidates > kMaxMaxCandidates) {
    throw ValueError("--max-candidates: " + std::to_string(max_candidates) +
                     " is out of range [1, " + std::to_string(kMaxMaxCandidates) + "]");
  }
  if (dry_run && !mat.empty()) {
    throw ValueError("--mat " + mat.string() + ": a dry run (--dry-run) writes nothing; drop one");
  }
  if (physical.enabled && (options.cost.output != runtime::half_car::kFR ||
                           options.cost.ride != runtime::RideCase::kBump)) {
    throw ValueError(
        "--physical with --objective: the physical stage re-optimises the paper's J, F_R over "
        "the bump; drop one");
  }
  validate_physical_stage(*this);
}

// Any host and any sites (issue 13): the candidates are port models there, except at the shipped
// host's accumulator inlet, which keeps the branch path (cli/host_placement.h).
void DesignRequest::validate_placement() const {
  if (!host.empty() && replace.empty()) {
    throw ValueError("--host " + host +
                     " needs --replace: the host elements the candidates take the place of "
                     "(e.g. --replace R_Au,R_Al)");
  }
  placement().validate();
}

}  // namespace hisnet::cli
