// The flags shared by `hisnet design` and the commands built on a study (design_flags.h).
#include "cli/design_flags.h"

#include <set>
#include <string>
#include <vector>

#include "cli/model_settings.h"
#include "cli/physical_stage.h"
#include "cli/ride_objective.h"
#include "cli/strict_numbers.h"
#include "network/element.h"
#include "network/errors.h"
#include "runtime/errors.h"

namespace hisnet::cli {

namespace {

// "R=1e5:1e11" -> (R, bounds); several items separated by ','.
void apply_bounds(const std::string& text, study::DesignBounds& bounds) {
  std::set<std::string> seen;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    if (item.empty()) continue;
    const auto eq = item.find('='), colon = item.find(':');
    const auto bad = [&](const std::string& why) {
      return ValueError("--bound " + item + ": " + why +
                        "; expected NAME=LO:HI, e.g. --bound R=1e6:1e10 (NAME is R, I, C, C_A "
                        "or an element name)");
    };
    if (eq == std::string::npos || eq == 0 || colon == std::string::npos || colon < eq) {
      throw bad("malformed");
    }
    const std::string name = item.substr(0, eq);
    const auto lo_value = parse_decimal(item.substr(eq + 1, colon - eq - 1));
    if (!lo_value) throw bad("LO is not a finite decimal number");
    const auto hi_value = parse_decimal(item.substr(colon + 1));
    if (!hi_value) throw bad("HI is not a finite decimal number");
    const double lo = *lo_value, hi = *hi_value;
    if (!seen.insert(name).second) throw bad(name + " is given twice; give each name once");
    if (is_valid_element_name(name)) {  // R, I, C, C_A or an element: a meaningful magnitude
      for (const double v : {lo, hi}) {
        try {
          check_coupled_value(name, kind_of_element_name(name), v);
        } catch (const ValueError& e) {
          throw bad(e.detail());
        }
      }
    }
    try {
      bounds.set(name, {lo, hi});
    } catch (const runtime::OptionError& e) {
      throw ValueError(std::string("--bound: ") + e.what());
    }
  }
}

// --vehicle-model full-car: the full car's options; its flags without it, and the half car's
// --bump-wheel with it, are refused by name.
void apply_vehicle_model(const DesignFlags& f, DesignRequest& r) {
  if (f.command == nullptr) return;  // a command without --vehicle-model
  const bool full_car = f.vehicle_model == "full-car";
  for (const char* flag : {"--layout", "--bump-corner", "--braking-deceleration", "--warp-limit"}) {
    if (!full_car && f.command->count(flag) > 0) {
      throw ValueError(std::string(flag) + " applies to --vehicle-model full-car only");
    }
  }
  if (!full_car) return;
  if (f.command->count("--bump-wheel") > 0) {
    throw ValueError(
        "--bump-wheel is the half car's; on the full car the bump's wheel is --bump-corner "
        "(FL, FR, RL, RR)");
  }
  if (!r.host.empty() && f.command->count("--layout") > 0) {
    throw ValueError("--layout with --host " + r.host +
                     ": the host's pipelines are the layout (docs/MODEL.md §3.9); drop one");
  }
  optimization::FullCarCostOptions o;
  o.layout = optimization::full_car_layout_named(f.layout);
  o.bump_corner = optimization::full_car_corner_named(f.bump_corner, "--bump-corner");
  o.braking = f.braking;
  o.warp_limit = f.warp_limit;
  r.options.full_car = o;
}

// --objective (design only): J over the bump at another output, or an output's RMS on the
// road; --cost peak on the road and the road's flags without it are refused by name.
void apply_objective(const DesignFlags& f, DesignRequest& r) {
  if (f.objective_flag == nullptr || f.command == nullptr) return;
  const bool road = is_road_objective(f.objective);
  if (road && f.command->count("--cost") > 0 && f.load.norm == "peak") {
    throw ValueError("--cost peak with --objective " + f.objective +
                     ": a random road has no peak; its J is the RMS (drop --cost)");
  }
  for (const char* flag : {"--road-class", "--road-speed"}) {
    if (!road && f.command->count(flag) > 0) {
      throw ValueError(std::string(flag) +
                       " applies only to a road objective (--objective road:OUTPUT); "
                       "--objective " +
                       f.objective + " measures J over the bump");
    }
  }
  apply_ride_objective(f.objective, f.road_class, r.options.cost, "--objective");
  r.names.add("cost.output", "--objective");
  r.names.add("cost.ride", "--objective");
}

}  // namespace

DesignRequest request_from_flags(const DesignCommand& c) {
  const DesignFlags& f = c.flags;
  DesignRequest r = c.request;
  r.settings = read_model_settings(f.vehicle, f.set);
  r.options.cost = load_case_options(f.load);
  apply_objective(f, r);
  std::string all;
  for (const auto& b : f.bound) all += (all.empty() ? "" : ",") + b;
  apply_bounds(all, r.options.bounds);
  apply_vehicle_model(f, r);
  r.options.optimizer.local = f.local == "cobyla"  ? optimization::LocalAlgorithm::kCobyla
                              : f.local == "ccsaq" ? optimization::LocalAlgorithm::kCcsaq
                                                   : optimization::LocalAlgorithm::kSlsqp;
  r.out = f.out;
  r.plots = !f.no_plots;
  r.physical.options.seed = r.options.seed;
  // --threads 1: the physical stage's two optimisations one after the other too.
  r.physical.options.parallel = r.options.threads != 1;
  // A host of the user's own: its numbers decide every result, so they are in every config hash.
  if (const HostPlacement placement = r.placement();
      placement.given() && !placement.is_shipped_host())
    r.options.host_netlist = read_host(placement).to_text();
  return r;
}

void add_candidate_options(CLI::App* cmd, DesignCommand& c) {
  DesignRequest& r = c.request;
  cmd->add_option("--network", r.networks,
                  "optimise this network instead of an enumeration (repeatable): an id such as "
                  "N12, an expression such as 'C | (R + I)', or a netlist file FILE.net with one "
                  "port (any two-terminal network)");
  cmd->add_option("--elements", r.elements, "element content of the candidates")
      ->capture_default_str()
      ->each([&r](const std::string&) { r.elements_given = true; });
  cmd->add_option("--host", r.host,
                  "host netlist: the HIS's pipelines, ports named after the chambers "
                  "(half car: left_upper.. or A1,A2,B1,B2; full car: front_left_upper .. "
                  "rear_right_lower, e.g. specs/hosts/his_cross_axle.net); default: "
                  "specs/hosts/his_single_axle.net, candidates at the accumulator inlet (full "
                  "car: the --layout's accumulator branches)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--replace", r.replace,
                  "host elements the candidates replace, e.g. R_Au,R_Al (mirrored in the other "
                  "pipeline by name, X_A.. <-> X_B..)");
  cmd->add_flag(
      "--no-mirror", [&r](std::int64_t) { r.mirror = false; },
      "place the candidates only at the listed elements, with values of their own at "
      "each (R1@R_Au ..)");
  cmd->add_flag(
      "--values-per-site", [&r](std::int64_t) { r.one_set = false; },
      "mirrored sites: element values of their own for each mirrored pair "
      "(R@R_Au at R_Au and R_Bu, R@R_Al at R_Al and R_Bl) instead of one set");
  cmd->add_flag("--port-model", r.port_model,
                "use the general port-operator model even at the shipped host's accumulator "
                "inlet (a cross-check of the branch path; derivative-free)");
  cmd->add_option("--vehicle", c.flags.vehicle, "JSON file overriding vehicle/HIS parameters");
  cmd->add_option("--set", c.flags.set, "vehicle parameters NAME=VALUE,... (docs/MODEL.md names)");
  cmd->add_option("--bound", c.flags.bound,
                  "search bounds NAME=LO:HI,... (R, I, C, C_A or an element name; defaults R "
                  "1e5:1e11, I 1e3:1e10, C 1e-13:1e-7, C_A 5e-11:2e-9)");
}

void add_search_options(CLI::App* cmd, DesignCommand& c) {
  study::DesignOptions& o = c.request.options;
  OptionNames& names = c.request.names;
  add_field_option(cmd, names, "--threads", "threads", o.threads,
                   "worker threads (0 = every core)");
  cmd->add_option("--seed", o.seed, "global seed (each candidate's seed derives from it)")
      ->capture_default_str();
  add_field_option(cmd, names, "--budget", "budget", o.budget,
                   "cap on the evaluations of one candidate over all its start sets (>= 10); the "
                   "search stops earlier when the candidate is certified");
  cmd->add_flag("--bound-benchmark", o.bound_benchmark,
                "apply --bound to the optimised benchmark too (default: it keeps the default "
                "ranges, so the improvements are measured against a fully optimised reference)");
  add_field_option(cmd, names, "--start-sets", "start_sets", o.start_sets,
                   "independent start sets that must reach the same optimum for a candidate to "
                   "be certified, [1, 100]");
  add_field_option(cmd, names, "--tolerance", "tolerance", o.tolerance,
                   "relative agreement of the start sets for the certificate, (0, 0.1]");
  add_field_option(cmd, names, "--max-sets", "max_sets", o.max_sets,
                   "independent start sets run at most per candidate, [start sets, 1000]");
  cmd->add_option("--local", c.flags.local,
                  "local solver of the start sets: slsqp (default) or ccsaq on exact gradients "
                  "from the generated Jacobians, or cobyla (derivative-free; docs/DESIGN.md)")
      ->check(CLI::IsMember({"cobyla", "slsqp", "ccsaq"}))
      ->capture_default_str();
  add_field_option(cmd, names, "--gradient-polish", "gradient_polish", o.gradient_polish,
                   "evaluations of an exact-gradient LD_SLSQP polish ending every start set, for "
                   "--local cobyla, [0, 10000] (0: none)");
  add_field_option(cmd, names, "--set-evaluations", "set_evaluations", o.set_evaluations,
                   "evaluations of one start set (0 = 300 + 250 per variable)");
  add_field_option(cmd, names, "--max-pole", "max_pole_magnitude", o.max_pole_magnitude,
                   "points with a pole faster than this (rad/s) are infeasible (numerically "
                   "unreliable)");
}

void add_objective_options(CLI::App* cmd, DesignCommand& c) {
  DesignFlags& f = c.flags;
  f.command = cmd;
  f.objective_flag =
      cmd->add_option("--objective", f.objective,
                      "what J measures: an output over the bump (J = F_R, the paper's; or F_L, "
                      "F_tR, F_tL, Delta_R, Delta_L, zdd_s, z_s; its peak, --cost rms its RMS), "
                      "or road:OUTPUT, that output's stationary RMS on the ISO 8608 road (e.g. "
                      "road:zdd_s); on the full car F_R, F_tR, Delta_R are the --bump-corner's, "
                      "docs/MODEL.md §5.8")
          ->capture_default_str();
  cmd->add_option("--road-class", f.road_class,
                  "ISO 8608 class A..H of the road of --objective road:OUTPUT")
      ->capture_default_str();
  add_field_option(cmd, c.request.names, "--road-speed", "rough_road.speed", f.load.cost.road.speed,
                   "speed on the road of --objective road:OUTPUT (m/s)");
}

void add_vehicle_model_options(CLI::App* cmd, DesignCommand& c) {
  DesignFlags& f = c.flags;
  f.command = cmd;
  cmd->add_option("--vehicle-model", f.vehicle_model,
                  "half-car (the paper's 4-DOF roll plane) or full-car (the 7-DOF car, the "
                  "candidates at the accumulator branches of --layout, or at --replace in a "
                  "full-car --host; J over the bump at "
                  "--bump-corner or --objective's, constraints: roll in the fishhook, pitch in "
                  "braking, warp "
                  "stiffness; derivative-free; docs/MODEL.md §5.8)")
      ->check(CLI::IsMember({"half-car", "full-car"}))
      ->capture_default_str();
  cmd->add_option("--layout", f.layout,
                  "full car without --host: the HIS layout the candidates sit in")
      ->check(CLI::IsMember({"cross-axle", "per-axle"}))
      ->capture_default_str();
  cmd->add_option("--bump-corner", f.bump_corner,
                  "full car: the corner that crosses the bump (J is its strut force, or "
                  "--objective's output "
                  "there; peak or RMS by --cost)")
      ->check(CLI::IsMember({"FL", "FR", "RL", "RR"}))
      ->capture_default_str();
  add_field_option(cmd, c.request.names, "--braking-deceleration", "braking.deceleration_g",
                   f.braking.deceleration_g, "full car: braking deceleration (g), (0, 2]");
  add_field_option(cmd, c.request.names, "--warp-limit", "full_car.warp_limit", f.warp_limit,
                   "full car: warp stiffness <= this x the benchmark's, [1, 100]");
}

}  // namespace hisnet::cli
