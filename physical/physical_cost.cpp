#include "physical/physical_cost.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "physical/errors.h"

namespace hisnet::physical {

SolverOptions stage_solver_options() {
  SolverOptions s;
  s.rtol = 1e-4;
  s.atol_factor = 10.0;
  s.max_order = 2;
  s.sample_step = 1e-3;
  s.max_steps = 50000;
  s.max_total_steps = 400000;  // ~1 s of CPU: a design that needs more is reported as failed
  return s;
}

PhysicalCostEvaluator::PhysicalCostEvaluator(const runtime::VehicleParameters& vehicle,
                                             const PhysicalCostOptions& options)
    : vehicle_(vehicle),
      options_(options),
      bump_(options.bump),
      fishhook_(vehicle, options.fishhook, options.solver.sample_step) {
  vehicle.validate();
  options.bump.validate();
  options.fishhook.validate();
  options.solver.validate();
}

PhysicalCostResult PhysicalCostEvaluator::evaluate(const PhysicalParameters& params,
                                                   const BranchDesign& branch,
                                                   const std::string& label) const {
  const auto start = std::chrono::steady_clock::now();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  PhysicalCostResult r;
  r.J = r.peak_roll = kInf;
  try {
    const PhysicalHisModel model(vehicle_, params, branch);
    RunOptions ro;
    ro.solver = options_.solver;
    ro.trace = false;
    ro.stop_at_limit = options_.stop_at_limit;
    ro.policy = options_.policy;
    const RunResult bump = simulate(model, bump_, ro, label + ", bump");
    const RunResult hook = simulate(model, fishhook_, ro, label + ", fishhook");
    r.J = options_.norm == runtime::CostNorm::kPeak ? bump.peak_abs[kOutFR] : bump.rms[kOutFR];
    r.peak_roll = hook.peak_abs[kOutTheta];
    r.bump_limits = bump.limits;
    r.fishhook_limits = hook.limits;
    r.violation = std::max(bump.limits.violation(model, options_.policy),
                           hook.limits.violation(model, options_.policy));
    for (const RunResult* run : {&bump, &hook}) {
      if (run->stopped_at < 0.0) continue;
      r.stopped_at_limit = true;
      const double T = run == &bump ? bump_.duration() : fishhook_.duration();
      r.violation = std::max(r.violation, 0.01 + (T - run->stopped_at) / T);
      r.flags.push_back(run->excitation + ": run ended at t = " + std::to_string(run->stopped_at) +
                        " s when a part left its limits (J and peak roll cover [0, t])");
    }
    for (auto& f : bump.limits.flags(model, "bump")) r.flags.push_back(std::move(f));
    for (auto& f : hook.limits.flags(model, "fishhook")) r.flags.push_back(std::move(f));
    r.peak_branch_flow = std::max(bump.peak_abs[kOutQbA], bump.peak_abs[kOutQbB]);
    r.peak_upper_port_flow = std::max(bump.peak_abs[kOutQA1], bump.peak_abs[kOutQB2]);
    r.peak_lower_port_flow = std::max(bump.peak_abs[kOutQA2], bump.peak_abs[kOutQB1]);
    r.bump_stats = bump.stats;
    r.fishhook_stats = hook.stats;
    r.ok = std::isfinite(r.J) && std::isfinite(r.peak_roll);
    if (!r.ok) r.message = label + ": non-finite J or peak roll";
  } catch (const SolverError& e) {
    r.message = e.what();
  } catch (const UserError& e) {  // a design the model cannot be built for (ModelError, ...)
    r.message = label + ": " + e.what();
  } catch (const std::invalid_argument& e) {
    r.message = label + ": " + e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace hisnet::physical
