#include "study/linear_start.h"

#include <numbers>

#include "runtime/errors.h"
#include "runtime/optimization/optimizer_presets.h"
#include "study/design_study.h"

namespace hisnet::study {

LinearStart optimise_linear_network(const runtime::NetworkModel& model,
                                    const runtime::VehicleParameters& vehicle, int budget,
                                    std::uint64_t seed) {
  DesignOptions options;
  options.budget = budget;
  options.seed = seed;
  options.threads = 1;
  options.optimizer = optimization::presets::linear_network_start();
  const DesignReport report = optimise_candidate(runtime::NetworkModel::find_builtin("benchmark"),
                                                 {model, "", "", {}}, vehicle, options);
  if (report.candidates.size() != 1)
    throw runtime::ModelError("the linear design study returned no result for '" + model.expr() +
                              "'");
  const CandidateResult& c = report.candidates.front();
  if (!c.feasible)
    throw runtime::ModelError("the linear optimisation of '" + model.expr() +
                              "' found no feasible point (" + c.status + ": " + c.message + ")");
  LinearStart out;
  out.values = c.values;
  out.J = c.J;
  out.peak_roll = c.peak_roll_deg * std::numbers::pi / 180.0;
  out.J_benchmark = report.benchmark.J;
  out.roll_benchmark = report.theta_ref_deg * std::numbers::pi / 180.0;
  out.optimisation = c.to_json();
  return out;
}

}  // namespace hisnet::study
