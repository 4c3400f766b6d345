#include "physical/linear_start.h"

#include "runtime/errors.h"
#include "runtime/optimization/design.h"
#include "runtime/optimization/optimizer_presets.h"

namespace hisnet::physical {

LinearStart optimise_linear_network(const runtime::NetworkModel& model,
                                    const runtime::VehicleParameters& vehicle, int budget,
                                    std::uint64_t seed) {
  optimization::DesignOptions options;
  options.budget = budget;
  options.seed = seed;
  options.threads = 1;
  options.optimizer = optimization::presets::linear_network_start();
  const optimization::DesignReport report =
      optimization::run_design(runtime::NetworkModel::find_builtin("benchmark"),
                               std::vector<runtime::NetworkModel>{model}, vehicle, options);
  if (report.candidates.size() != 1)
    throw runtime::ModelError("the linear design study returned no result for '" + model.expr() +
                              "'");
  const optimization::CandidateResult& c = report.candidates.front();
  if (!c.feasible)
    throw runtime::ModelError("the linear optimisation of '" + model.expr() +
                              "' found no feasible point (" + c.status + ": " + c.message + ")");
  LinearStart out;
  out.values = c.values;
  out.J = c.J;
  out.peak_roll = c.peak_roll_deg * 3.14159265358979323846 / 180.0;
  out.J_benchmark = report.benchmark.J;
  out.roll_benchmark = report.theta_ref_deg * 3.14159265358979323846 / 180.0;
  out.optimisation = c.to_json();
  return out;
}

}  // namespace hisnet::physical
