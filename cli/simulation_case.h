#pragma once
/// \file
/// One load case of `hisnet simulate` (and of the Python module's Model.simulate): the
/// scenario (bump, fishhook or rough road), its load-case and road options, and the run of one
/// bound model over it. The options are CLI11 options in both front ends, so that a bad value
/// gets the same message ("--bump-height: 0.7 is out of range (0, 0.5] (m)") wherever it came
/// from.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/load_case_flags.h"
#include "cli/option_names.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/models/network_model.h"
#include "runtime/numerics/input_history.h"
#include "runtime/numerics/metrics.h"
#include "runtime/numerics/simulator.h"
#include "runtime/vehicle/cost_evaluator.h"

namespace hisnet::cli {

struct SimulationCase {
  std::string scenario;  ///< bump, fishhook or road
  LoadCaseFlags load;
  std::string road_class = "C";
  double road_speed = 20.0;
  double road_duration = 10.0;
  std::uint64_t road_seed = 1;
  OptionNames names;  ///< which option gave each field (for error messages)
};

/// Adds --scenario (required) and the load-case and rough-road options to `cmd`.
void add_simulation_case_options(CLI::App* cmd, SimulationCase& c);

/// The load-case options and the rough road, each checked (the road's sample count included);
/// throws a UserError naming the option. Call before any long work.
struct CheckedSimulationCase {
  runtime::CostOptions cost;
  runtime::RoughRoadOptions road;
};
CheckedSimulationCase check_simulation_case(const SimulationCase& c);

/// One simulated response with everything that produced it.
struct SimulationRun {
  runtime::StateSpace ss;
  runtime::InputHistory history;
  runtime::SimulationResult result;
  runtime::OutputMetrics metrics;
};

/// Simulates `model` at `bound` over the checked case from rest. Throws SingularNetworkError
/// "the bump response of EXPR cannot be simulated: ..." when the model is unstable or its
/// response overflows.
SimulationRun simulate_case(const SimulationCase& c, const CheckedSimulationCase& checked,
                            const runtime::NetworkModel& model,
                            const runtime::VehicleParameters& vehicle,
                            const std::vector<double>& bound);

/// The SI unit of a half-car output (docs/MODEL.md §2): m, rad, m/s^2 or N.
const char* output_unit(const std::string& output);

}  // namespace hisnet::cli
