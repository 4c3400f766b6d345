/// \file
/// The local stages (optimizer_stage.h). Each runs once per start point on its share of the
/// budget; the best feasible point is recorded by the run, whatever NLopt returns.

#include <nlopt.h>

#include <algorithm>
#include <cmath>

#include "runtime/optimization/optimizer_stage.h"

namespace hisnet::optimization {

namespace {

/// The constraints are O(1) (the caller scales them): SLSQP's last iterates sit ~1e-12 outside
/// an active constraint; 1e-9 inside costs ~1e-9 of f.
constexpr double kGradientConstraintMargin = 1e-9;

/// One local NLopt method.
struct LocalMethod {
  nlopt_algorithm algorithm;
  const char* name;  ///< StageReport::algorithm (before "(epigraph)" and " refine")
  bool penalty;      ///< on the exact L1 penalty instead of NLopt's constraints
  bool gradient;     ///< needs OptimizerOptions::evaluate_with_gradient
};

constexpr LocalMethod kCobyla{NLOPT_LN_COBYLA, "LN_COBYLA", false, false};
constexpr LocalMethod kSbplxPenalty{NLOPT_LN_SBPLX, "LN_SBPLX(penalty)", true, false};
constexpr LocalMethod kSlsqp{NLOPT_LD_SLSQP, "LD_SLSQP", false, true};
constexpr LocalMethod kCcsaq{NLOPT_LD_CCSAQ, "LD_CCSAQ", false, true};

std::string stage_name(const std::string& name, const StageStart& start) {
  return start.refine ? name + " refine" : name;
}

/// The method on u: with the constraints (or, for SBPLX, on f + w sum max(0, g_i)).
class DirectLocalStage final : public Stage {
 public:
  explicit DirectLocalStage(const LocalMethod& method) : method_(method) {}

  StageOutcome run(OptimizationRun& run, const StageStart& start) const override {
    const OptimizerOptions& options = run.options();
    run.set_mode({method_.penalty, false, method_.gradient ? kGradientConstraintMargin : 0.0});
    OptHandle o = make_opt(method_.algorithm, static_cast<unsigned>(run.n()));
    nlopt_set_min_objective(o.get(), objective_callback, &run);
    if (!method_.penalty) add_constraints(o.get(), run);
    nlopt_set_xtol_abs1(o.get(), options.xtol_abs);
    nlopt_set_ftol_rel(o.get(), options.ftol_rel);
    nlopt_set_initial_step1(o.get(), start.step);
    std::vector<double> u = start.u;
    for (double& v : u) v = std::clamp(v, 0.0, 1.0);
    StageOutcome out =
        run_nlopt(run, o.get(), std::move(u), start.evaluations, stage_name(method_.name, start));
    out.failure_is_soft = method_.gradient;
    run.set_mode({});
    return out;
  }

 private:
  LocalMethod method_;
};

/// The method on the epigraph form (objective parts): variables (u, t), minimise t subject to
/// the constraints and part_i(u) - t <= 0; t starts at the objective of u (docs/DESIGN.md).
class EpigraphLocalStage final : public Stage {
 public:
  explicit EpigraphLocalStage(const LocalMethod& method) : method_(method) {}

  StageOutcome run(OptimizationRun& run, const StageStart& start) const override {
    const OptimizerOptions& options = run.options();
    const unsigned n = static_cast<unsigned>(run.n());
    const int before = run.evaluations();
    std::vector<double> x = start.u;
    for (double& v : x) v = std::clamp(v, 0.0, 1.0);
    const Record& r0 = run.point(x.data());
    const double t0 = r0.ok ? r0.f : options.failure_objective;
    const double scale = std::max(1.0, std::abs(t0));
    OptHandle o = make_opt(method_.algorithm, n + 1, false);
    std::vector<double> lo(n + 1, 0.0), hi(n + 1, 1.0), dx(n + 1, start.step),
        xtol(n + 1, options.xtol_abs);
    lo[n] = t0 - 10.0 * scale;
    hi[n] = t0 + 10.0 * scale;
    dx[n] = 1e-2 * scale;
    xtol[n] = 1e-9 * scale;
    nlopt_set_lower_bounds(o.get(), lo.data());
    nlopt_set_upper_bounds(o.get(), hi.data());
    nlopt_set_min_objective(o.get(), objective_callback, &run);
    run.set_mode({false, true, method_.gradient ? kGradientConstraintMargin : 0.0});
    add_constraints(o.get(), run);
    nlopt_set_xtol_abs(o.get(), xtol.data());
    nlopt_set_ftol_rel(o.get(), options.ftol_rel);
    nlopt_set_initial_step(o.get(), dx.data());
    x.push_back(t0);  // t is not in [0, 1]
    StageOutcome out =
        run_nlopt(run, o.get(), std::move(x), start.evaluations - (run.evaluations() - before),
                  stage_name(std::string(method_.name) + "(epigraph)", start));
    out.failure_is_soft = method_.gradient;
    run.set_mode({});
    return out;
  }

 private:
  LocalMethod method_;
};

/// No local polish: the answer is the global stage's best point.
class NoLocalStage final : public Stage {
 public:
  bool active() const override { return false; }
  StageOutcome run(OptimizationRun&, const StageStart&) const override { return {}; }
};

}  // namespace

std::unique_ptr<Stage> make_local_stage(const OptimizerOptions& options) {
  const LocalMethod* method = nullptr;
  switch (options.local) {
    case LocalAlgorithm::kCobyla:
      method = &kCobyla;
      break;
    case LocalAlgorithm::kSbplxPenalty:
      method = &kSbplxPenalty;
      break;
    case LocalAlgorithm::kSlsqp:
      method = &kSlsqp;
      break;
    case LocalAlgorithm::kCcsaq:
      method = &kCcsaq;
      break;
    case LocalAlgorithm::kNone:
      return std::make_unique<NoLocalStage>();
  }
  if (method == nullptr) return std::make_unique<NoLocalStage>();
  if (!method->penalty && options.objective_parts > 0) {
    return std::make_unique<EpigraphLocalStage>(*method);
  }
  return std::make_unique<DirectLocalStage>(*method);
}

}  // namespace hisnet::optimization
