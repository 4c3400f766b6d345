#include "cli/host_placement.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>

#include "cli/network_input.h"
#include "enumeration/placement.h"
#include "hisnet_design_generated/case_study_host.h"
#include "network/errors.h"
#include "network/host_pipelines.h"
#include "runtime/models/builtin_models.h"

namespace hisnet::cli {

std::vector<std::string> HostPlacement::sites() const {
  if (replace.empty()) return {};
  return parse_element_list(replace, "--replace");
}

Netlist read_host(const HostPlacement& placement) { return Netlist::read_file(placement.host); }

bool HostPlacement::is_shipped_host() const {
  if (!given()) return false;
  const Netlist shipped = Netlist::parse(kCaseStudyHostNetlist, "specs/hosts/his_single_axle.net");
  return read_host(*this).to_text() == shipped.to_text();
}

bool HostPlacement::is_full_car_host() const {
  return given() && hisnet::is_full_car_host(host_pipelines(read_host(*this)));
}

bool HostPlacement::is_accumulator_inlet_of_shipped_host() const {
  if (!given() || replace.empty() || !mirror || !one_set) return false;
  if (!is_shipped_host()) return false;
  const Netlist given_host = read_host(*this);
  std::vector<std::string> s = mirrored_sites(given_host, sites());
  std::sort(s.begin(), s.end());
  return s == std::vector<std::string>{"R_Aa", "R_Ba"};
}

void HostPlacement::validate() const {
  if (!given()) {
    if (!replace.empty()) throw ValueError("--replace needs --host (the netlist to place into)");
    if (!mirror) throw ValueError("--no-mirror needs --host and --replace");
    if (port_model) throw ValueError("--port-model needs --host");
    if (!one_set) throw ValueError("--values-per-site needs --host and --replace");
    return;
  }
  if (!mirror && replace.empty()) throw ValueError("--no-mirror needs --replace");
  if (!one_set && replace.empty()) throw ValueError("--values-per-site needs --replace");
  if (!one_set && !mirror) {
    throw ValueError(
        "--values-per-site is for mirrored sites; without mirroring every site has "
        "values of its own already");
  }
  const Netlist h = read_host(*this);
  std::vector<std::string> placed;  // the host elements the candidate replaces
  if (!replace.empty()) placed = mirror ? mirrored_sites(h, sites()) : sites();
  // The host's own values go into the vehicle model as they stand: each must mean something
  // physically (docs/MODEL.md 4.1), as a netlist's values must for tf, ss and simulate. A
  // replaced element's value is never used.
  for (const NetlistElement& e : h.elements()) {
    if (!e.value || std::find(placed.begin(), placed.end(), e.name) != placed.end()) continue;
    try {
      check_coupled_value(e.name, e.kind, *e.value);
    } catch (const ValueError& err) {
      throw ParseError(h.source(), e.line, e.value_column, err.what());
    }
  }
  if (!replace.empty() && !mirror) {
    for (const auto& s : sites()) {
      if (!h.find_element(s)) {
        std::string list;
        for (const auto& e : h.elements()) list += (list.empty() ? "" : ", ") + e.name;
        throw ValueError("--replace " + replace + ": host " + host + " has no element '" + s +
                         "'; its elements are " + list);
      }
    }
  }
}

NetworkModelArgument model_for_placement(const std::string& network, const HostPlacement& placement,
                                         bool full_car) {
  placement.validate();
  if (placement.given() && placement.is_full_car_host() != full_car) {
    throw ValueError(
        "--host " + placement.host +
        (full_car ? ": a half-car host (its ports are the half car's chambers); the full car "
                    "needs a host whose ports are the corner chambers front_left_upper ... "
                    "rear_right_lower, e.g. specs/hosts/his_cross_axle.net"
                  : ": a full-car host (its ports are the corner chambers); only hisnet full-car "
                    "and hisnet design --vehicle-model full-car take it (docs/MODEL.md §3.9)"));
  }
  if (!placement.needs_port_model()) return model_for_network_argument(network);
  const std::string host_id = std::filesystem::path(placement.host).stem().string();
  if (placement.replace.empty()) {
    if (network != "R" && network != "benchmark") {
      throw ValueError("--network " + network +
                       " needs --replace: the host elements the candidate takes the place of");
    }
    return {port_network_model(placement, nullptr, host_id), std::nullopt};
  }
  check_builtin_id(network, "--network");
  const auto builtin = runtime::BuiltinModels::instance().by_id(network);
  if (!builtin && network != "benchmark" && names_netlist_file(network)) {
    NetworkInput input = read_network_argument(network);
    const std::string id = std::filesystem::path(network).stem().string();
    runtime::NetworkModel m = port_network_model(placement, input.netlist, id);
    return {std::move(m), std::move(input.netlist)};
  }
  const std::string text = builtin ? builtin->expr() : network == "benchmark" ? "R" : network;
  const SpNetwork candidate = parse_sp_network(text);
  return {port_network_model(placement, &candidate, network), std::nullopt};
}

void add_host_placement_options(CLI::App& command, HostPlacement& placement) {
  command
      .add_option("--host", placement.host,
                  "host netlist: the HIS's pipelines, ports named after the chambers "
                  "(half car: left_upper.. or A1,A2,B1,B2; full car, hisnet full-car only: "
                  "front_left_upper .. rear_right_lower); default: the shipped half-car host "
                  "specs/hosts/his_single_axle.net, candidate at the accumulator inlet (full-car: "
                  "the built-in layouts)")
      ->check(CLI::ExistingFile);
  command.add_option("--replace", placement.replace,
                     "host elements the candidate replaces, e.g. R_Au,R_Al (mirrored in the other "
                     "pipeline by name, X_A.. <-> X_B..; none: the host as it is)");
  command.add_flag(
      "--no-mirror", [&placement](std::int64_t) { placement.mirror = false; },
      "place the candidate only at the listed elements, with values of its own at "
      "each (R1@R_Au ..)");
  command.add_flag(
      "--values-per-site", [&placement](std::int64_t) { placement.one_set = false; },
      "mirrored sites: element values of their own for each mirrored pair "
      "(R@R_Au at R_Au and R_Bu, R@R_Al at R_Al and R_Bl) instead of one set");
  command.add_flag("--port-model", placement.port_model,
                   "use the general port-operator model even at the shipped host's accumulator "
                   "inlet (a cross-check of the branch path; derivative-free)");
}

}  // namespace hisnet::cli
