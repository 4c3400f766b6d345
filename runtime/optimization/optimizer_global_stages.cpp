/// \file
/// The global stages (optimizer_stage.h). Each runs once, from the initial point, on its share
/// of the budget; every evaluation is archived by the caller for the local starts.

#include <nlopt.h>

#include <algorithm>
#include <random>

#include "runtime/optimization/optimizer_stage.h"

namespace hisnet::optimization {

namespace {

std::vector<double> clamped(std::vector<double> u) {
  for (double& v : u) v = std::clamp(v, 0.0, 1.0);
  return u;
}

/// GN_ISRES with the constraints (stochastic ranking).
class IsresStage final : public Stage {
 public:
  StageOutcome run(OptimizationRun& run, const StageStart& start) const override {
    const OptimizerOptions& options = run.options();
    OptHandle o = make_opt(NLOPT_GN_ISRES, static_cast<unsigned>(run.n()));
    nlopt_set_min_objective(o.get(), objective_callback, &run);
    add_constraints(o.get(), run);
    if (options.isres_population > 0) nlopt_set_population(o.get(), options.isres_population);
    nlopt_set_ftol_rel(o.get(), 1e-15);
    nlopt_set_xtol_abs1(o.get(), 1e-12);
    return run_nlopt(run, o.get(), clamped(start.u), start.evaluations, "GN_ISRES");
  }
};

/// AUGLAG over GN_DIRECT_L (deterministic) or GN_CRS2_LM; the subsidiary gets a quarter of the
/// share per outer iteration and its own tolerances.
class AuglagStage final : public Stage {
 public:
  explicit AuglagStage(bool direct) : direct_(direct) {}

  StageOutcome run(OptimizationRun& run, const StageStart& start) const override {
    const unsigned n = static_cast<unsigned>(run.n());
    OptHandle sub = make_opt(direct_ ? NLOPT_GN_DIRECT_L : NLOPT_GN_CRS2_LM, n);
    nlopt_set_maxeval(sub.get(), std::max(10, start.evaluations / 4));
    nlopt_set_ftol_rel(sub.get(), 1e-12);
    nlopt_set_xtol_abs1(sub.get(), 1e-9);
    OptHandle o = make_opt(NLOPT_AUGLAG, n);
    nlopt_set_min_objective(o.get(), objective_callback, &run);
    add_constraints(o.get(), run);
    nlopt_set_local_optimizer(o.get(), sub.get());
    nlopt_set_ftol_rel(o.get(), 1e-12);
    nlopt_set_xtol_abs1(o.get(), 1e-9);
    return run_nlopt(run, o.get(), clamped(start.u), start.evaluations,
                     direct_ ? "AUGLAG(GN_DIRECT_L)" : "AUGLAG(GN_CRS2_LM)");
  }

 private:
  bool direct_;
};

/// A seeded Latin-hypercube sample of the unit box, start.evaluations points (the initial point
/// is not used): the archive the local starts come from.
class LatinHypercubeStage final : public Stage {
 public:
  StageOutcome run(OptimizationRun& run, const StageStart& start) const override {
    const std::size_t n = run.n();
    std::mt19937_64 rng(stage_seed(run.options().seed, 2));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int m = start.evaluations;
    std::vector<std::vector<int>> perm(n, std::vector<int>(static_cast<std::size_t>(m)));
    for (auto& p : perm) {
      for (int k = 0; k < m; ++k) p[static_cast<std::size_t>(k)] = k;
      for (int k = m - 1; k > 0; --k) {
        std::uniform_int_distribution<int> pick(0, k);
        std::swap(p[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(pick(rng))]);
      }
    }
    Record r;
    r.u.resize(n);
    for (int k = 0; k < m && !run.stopped(); ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        r.u[i] = (perm[i][static_cast<std::size_t>(k)] + unit(rng)) / m;
      }
      if (!run.evaluate_direct(r, false)) break;
    }
    StageOutcome out;
    out.algorithm = "LATIN_HYPERCUBE";
    out.result = run.stopped() ? NLOPT_FORCED_STOP : NLOPT_MAXEVAL_REACHED;
    return out;
  }
};

/// No global stage: the local stages start from the initial point and seeded random points.
class NoGlobalStage final : public Stage {
 public:
  bool active() const override { return false; }
  StageOutcome run(OptimizationRun&, const StageStart&) const override { return {}; }
};

}  // namespace

std::unique_ptr<Stage> make_global_stage(const OptimizerOptions& options) {
  switch (options.global) {
    case GlobalAlgorithm::kIsres:
      return std::make_unique<IsresStage>();
    case GlobalAlgorithm::kAuglagDirectL:
      return std::make_unique<AuglagStage>(true);
    case GlobalAlgorithm::kAuglagCrs2:
      return std::make_unique<AuglagStage>(false);
    case GlobalAlgorithm::kLatinHypercube:
      return std::make_unique<LatinHypercubeStage>();
    case GlobalAlgorithm::kNone:
      break;
  }
  return std::make_unique<NoGlobalStage>();
}

}  // namespace hisnet::optimization
