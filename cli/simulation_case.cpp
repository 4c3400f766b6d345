#include "cli/simulation_case.h"

#include "network/errors.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::cli {

void add_simulation_case_options(CLI::App* cmd, SimulationCase& c) {
  cmd->add_option("--scenario", c.scenario, "load case")
      ->required()
      ->check(CLI::IsMember({"bump", "fishhook", "road"}));
  // A simulation has no cost J: no --cost.
  add_load_case_options(cmd, c.load, c.names, CostNormFlag::kWithout);
  add_field_option(cmd, c.names, "--road-class", "rough_road.class", c.road_class,
                   "ISO 8608 class A..H");
  add_field_option(cmd, c.names, "--road-speed", "rough_road.speed", c.road_speed,
                   "speed on the rough road (m/s)");
  add_field_option(cmd, c.names, "--road-duration", "rough_road.duration", c.road_duration,
                   "rough-road window (s)");
  cmd->add_option("--road-seed", c.road_seed, "seed of the road phases")->capture_default_str();
}

CheckedSimulationCase check_simulation_case(const SimulationCase& c) {
  CheckedSimulationCase checked;
  checked.cost = load_case_options(c.load);
  c.names.check([&] { checked.cost.validate(); });
  if (c.scenario != "road") return checked;
  runtime::RoughRoadOptions& road = checked.road;
  c.names.check([&] {
    road.road_class = runtime::parse_road_class(c.road_class);
    road.speed = c.road_speed;
    road.duration = c.road_duration;
    road.seed = c.road_seed;
    road.validate();
  });
  const double step = checked.cost.step;
  if (road.duration / step > runtime::kMaxSamples) {
    throw ValueError("--step " + runtime::format_number(step) + " with --road-duration " +
                     runtime::format_number(road.duration) + " asks for more than " +
                     runtime::format_number(runtime::kMaxSamples) + " samples; use a step >= " +
                     runtime::format_number(road.duration / runtime::kMaxSamples) + " s");
  }
  return checked;
}

SimulationRun simulate_case(const SimulationCase& c, const CheckedSimulationCase& checked,
                            const runtime::NetworkModel& model,
                            const runtime::VehicleParameters& vehicle,
                            const std::vector<double>& bound) {
  const runtime::CostOptions& cost = checked.cost;
  SimulationRun run;
  run.ss = model.state_space(vehicle, bound);
  if (c.scenario == "bump") {
    run.history = runtime::Bump(cost.bump).input_history(cost.step);
  } else if (c.scenario == "fishhook") {
    run.history = runtime::Fishhook(cost.fishhook).input_history(vehicle, cost.step);
  } else if (c.scenario == "road") {
    run.history = runtime::RoughRoad(checked.road).input_history(cost.step);
  } else {
    throw ValueError("--scenario " + c.scenario +
                     ": unknown load case; expected bump, fishhook or road");
  }
  run.result = runtime::simulate(run.ss, run.history, {cost.step, cost.hold});
  if (!run.result.ok()) {
    throw SingularNetworkError("the " + c.scenario + " response of " + model.expr() +
                               " cannot be simulated: " + run.result.message);
  }
  run.metrics = runtime::output_metrics(run.result);
  return run;
}

const char* output_unit(const std::string& output) {
  if (output == "z_s" || output == "Delta_L" || output == "Delta_R") return "m";
  if (output == "theta") return "rad";
  if (output == "zdd_s") return "m/s^2";
  return "N";
}

}  // namespace hisnet::cli
