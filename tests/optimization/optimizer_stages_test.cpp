// The optimiser's parts behind optimize(): the run state, the start choice and the stages.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "runtime/optimization/optimizer_run.h"
#include "runtime/optimization/optimizer_stage.h"
#include "runtime/optimization/optimizer_starts.h"

namespace hisnet::optimization {
namespace {

// min x + y  s.t.  x y >= 100 on [1e-2, 1e4]^2 (optimum x = y = 10).
Evaluation product_problem(std::span<const double> x) {
  return {x[0] + x[1], 1.0 - x[0] * x[1] / 100.0, true, ""};
}

std::vector<Variable> two_variables() { return {{"x", 1e-2, 1e4, 0.0}, {"y", 1e-2, 1e4, 0.0}}; }

Record at(std::vector<double> u) {
  Record r;
  r.u = std::move(u);
  return r;
}

TEST(OptimizationRun, RecordsTheBestFeasibleAndTheLeastInfeasiblePoint) {
  const auto vars = two_variables();
  const EvaluationFunction f = product_problem;
  OptimizerOptions o;
  OptimizationRun run(vars, f, o);
  for (const std::vector<double>& u : std::vector<std::vector<double>>{
           {0.5, 0.5}, {0.9, 0.9}, {0.7, 0.7}, {0.1, 0.1}, {0.2, 0.2}}) {
    Record r = at(u);
    ASSERT_TRUE(run.evaluate_direct(r, false));
  }
  ASSERT_TRUE(run.have_feasible());
  EXPECT_EQ(run.best_feasible().u, (std::vector<double>{0.7, 0.7}));
  ASSERT_TRUE(run.have_ok());
  EXPECT_EQ(run.least_infeasible().u, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(run.evaluations(), 5);
}

TEST(OptimizationRun, KeepsOneEvaluationForTheRecheckAndPenalisesPastTheBudget) {
  const auto vars = two_variables();
  const EvaluationFunction f = product_problem;
  OptimizerOptions o;
  o.max_evaluations = 10;
  OptimizationRun run(vars, f, o);
  EXPECT_EQ(run.remaining(), 9);
  for (int k = 0; k < 9; ++k) {
    Record r = at({0.7, 0.1 * k});
    run.evaluate_direct(r, false);
  }
  Record refused = at({0.7, 0.7});
  EXPECT_FALSE(run.evaluate_direct(refused, false));
  EXPECT_EQ(run.evaluations(), 9);
  const std::vector<double> u{0.3, 0.3};
  const Record& p = run.point(u.data());  // what NLopt would see
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.f, o.failure_objective);
  EXPECT_EQ(run.reason(), StopReason::kBudget);
  Record recheck = at({0.7, 0.7});
  EXPECT_TRUE(run.evaluate_direct(recheck, true));
  EXPECT_EQ(run.evaluations(), 10);
}

TEST(OptimizationRun, AFailedEvaluationIsAFinitePenaltyAndCounted) {
  const auto vars = two_variables();
  const EvaluationFunction f = [](std::span<const double>) {
    return Evaluation{NAN, 0.0, true, ""};
  };
  OptimizerOptions o;
  o.local = LocalAlgorithm::kSbplxPenalty;
  OptimizationRun run(vars, f, o);
  const std::vector<double> u{0.5, 0.5};
  EXPECT_EQ(run.objective_value(u.data(), nullptr), o.failure_objective);
  run.set_mode({true, false, 0.0});
  const std::vector<double> v{0.6, 0.5};
  EXPECT_EQ(run.objective_value(v.data(), nullptr),
            o.failure_objective + o.penalty_weight * o.failure_constraint);
  EXPECT_EQ(run.failed(), 2);
  EXPECT_NE(run.first_failure().find("non-finite"), std::string::npos) << run.first_failure();
}

TEST(OptimizerStarts, FeasiblePointsByObjectiveFirstThenInfeasibleOnesAllDistinct) {
  OptimizerOptions o;
  o.start_separation = 0.1;
  std::vector<Record> archive;
  auto add = [&](std::vector<double> u, double f, double g) {
    Record r = at(std::move(u));
    r.f = f;
    r.g = g;
    r.ok = true;
    archive.push_back(r);
  };
  add({0.1, 0.1}, 5.0, -1.0);
  add({0.5, 0.5}, 1.0, 2.0);    // infeasible
  add({0.12, 0.1}, 4.0, -1.0);  // near the first, better: chosen instead of it
  add({0.9, 0.9}, 6.0, -1.0);
  const auto starts = choose_starts(archive, {}, {0.5, 0.5}, o);
  ASSERT_EQ(starts.size(), 3u);
  EXPECT_EQ(starts[0], (std::vector<double>{0.12, 0.1}));
  EXPECT_EQ(starts[1], (std::vector<double>{0.9, 0.9}));
  EXPECT_EQ(starts[2], (std::vector<double>{0.5, 0.5}));
}

TEST(OptimizerStarts, WarmStartsComeFirstAndPushAsideTheArchivesNearPoints) {
  OptimizerOptions o;
  o.start_separation = 0.1;
  std::vector<Record> archive{at({0.31, 0.3}), at({0.8, 0.8})};
  for (Record& r : archive) {
    r.f = 1.0;
    r.g = -1.0;
    r.ok = true;
  }
  const auto starts = choose_starts(archive, {{0.3, 0.3}}, {0.5, 0.5}, o);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[0], (std::vector<double>{0.3, 0.3}));
  EXPECT_EQ(starts[1], (std::vector<double>{0.8, 0.8}));
}

TEST(OptimizerStarts, WithoutAGlobalStageTheInitialPointAndSeededRandomPoints) {
  OptimizerOptions o;
  o.global = GlobalAlgorithm::kNone;
  const auto a = choose_starts({}, {}, {0.5, 0.25}, o);
  ASSERT_EQ(a.size(), kMaxStarts);
  EXPECT_EQ(a[0], (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(a, choose_starts({}, {}, {0.5, 0.25}, o));
  o.seed = 2;
  EXPECT_NE(a[1], choose_starts({}, {}, {0.5, 0.25}, o)[1]);
}

TEST(OptimizerStages, TheNoneStagesAreInactive) {
  OptimizerOptions o;
  o.global = GlobalAlgorithm::kNone;
  o.local = LocalAlgorithm::kNone;
  EXPECT_FALSE(make_global_stage(o)->active());
  EXPECT_FALSE(make_local_stage(o)->active());
  o.global = GlobalAlgorithm::kIsres;
  o.local = LocalAlgorithm::kCobyla;
  EXPECT_TRUE(make_global_stage(o)->active());
  EXPECT_TRUE(make_local_stage(o)->active());
}

StageOutcome run_local_stage(const OptimizerOptions& o, bool refine) {
  const auto vars = two_variables();
  const EvaluationFunction f = product_problem;
  OptimizationRun run(vars, f, o);
  return make_local_stage(o)->run(run, {{0.7, 0.7}, 100, 0.05, refine});
}

TEST(OptimizerStages, LocalStagesAreNamedByMethodFormAndRefinement) {
  OptimizerOptions o;
  o.local = LocalAlgorithm::kCobyla;
  EXPECT_EQ(run_local_stage(o, false).algorithm, "LN_COBYLA");
  EXPECT_EQ(run_local_stage(o, true).algorithm, "LN_COBYLA refine");
  o.local = LocalAlgorithm::kSbplxPenalty;
  EXPECT_EQ(run_local_stage(o, false).algorithm, "LN_SBPLX(penalty)");
  o.local = LocalAlgorithm::kCobyla;
  o.objective_parts = 1;
  const auto parts = [](std::span<const double> x) {
    Evaluation e = product_problem(x);
    e.f_parts = {e.f};
    return e;
  };
  const auto vars = two_variables();
  const EvaluationFunction f = parts;
  OptimizationRun run(vars, f, o);
  const StageOutcome out = make_local_stage(o)->run(run, {{0.7, 0.7}, 100, 0.05, true});
  EXPECT_EQ(out.algorithm, "LN_COBYLA(epigraph) refine");
  EXPECT_FALSE(out.failure_is_soft);
  EXPECT_TRUE(run.have_feasible());
}

TEST(OptimizerStages, AGlobalStageStaysWithinItsShare) {
  const auto vars = two_variables();
  const EvaluationFunction f = product_problem;
  for (GlobalAlgorithm g : {GlobalAlgorithm::kIsres, GlobalAlgorithm::kAuglagDirectL,
                            GlobalAlgorithm::kAuglagCrs2, GlobalAlgorithm::kLatinHypercube}) {
    OptimizerOptions o;
    o.global = g;
    OptimizationRun run(vars, f, o);
    const StageOutcome out = make_global_stage(o)->run(run, {{0.5, 0.5}, 200, 0.0, false});
    EXPECT_LE(run.evaluations(), 200) << out.algorithm;
    EXPECT_GT(run.evaluations(), 0) << out.algorithm;
    EXPECT_TRUE(run.have_feasible()) << out.algorithm;
  }
}

}  // namespace
}  // namespace hisnet::optimization
