#include "runtime/optimization/optimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "runtime/errors.h"

namespace hisnet::optimization {
namespace {

// min x + y  s.t.  x y >= 100, x, y in [1e-2, 1e4]: optimum x = y = 10, f = 20.
Evaluation product_problem(std::span<const double> x) {
  return {x[0] + x[1], 1.0 - x[0] * x[1] / 100.0, true, ""};
}

std::vector<Variable> two_variables() { return {{"x", 1e-2, 1e4, 0.0}, {"y", 1e-2, 1e4, 0.0}}; }

TEST(Optimizer, RecoversTheConstrainedOptimumOfAnAnalyticProblem) {
  OptimizerOptions o;
  o.max_evaluations = 3000;
  const OptimizeResult r = optimize(two_variables(), product_problem, o);
  ASSERT_TRUE(r.usable()) << r.message;
  EXPECT_NEAR(r.x[0], 10.0, 1e-3);
  EXPECT_NEAR(r.x[1], 10.0, 1e-3);
  EXPECT_NEAR(r.f, 20.0, 1e-4);
  EXPECT_LE(r.g, 0.0);
  EXPECT_EQ(r.on_bound[0], BoundHit::kNone);
  EXPECT_EQ(r.on_bound[1], BoundHit::kNone);
}

TEST(Optimizer, EveryGlobalAndLocalCombinationFindsTheOptimum) {
  for (GlobalAlgorithm g :
       {GlobalAlgorithm::kIsres, GlobalAlgorithm::kAuglagDirectL, GlobalAlgorithm::kAuglagCrs2,
        GlobalAlgorithm::kLatinHypercube, GlobalAlgorithm::kNone}) {
    for (LocalAlgorithm l : {LocalAlgorithm::kCobyla, LocalAlgorithm::kSbplxPenalty}) {
      OptimizerOptions o;
      o.max_evaluations = 3000;
      o.global = g;
      o.local = l;
      const OptimizeResult r = optimize(two_variables(), product_problem, o);
      ASSERT_TRUE(r.feasible) << r.message;
      EXPECT_NEAR(r.f, 20.0, 0.05)
          << static_cast<int>(g) << "/" << static_cast<int>(l) << ": " << r.message;
    }
  }
}

TEST(Optimizer, ExtraConstraintsAreAllHonoured) {
  // min x + y with x y >= 100 (g) and y >= 2 x (extra): optimum x = sqrt(50), y = 2 sqrt(50).
  auto f = [](std::span<const double> x) {
    return Evaluation{x[0] + x[1], 1.0 - x[0] * x[1] / 100.0, true, "", {2.0 * x[0] / x[1] - 1.0}};
  };
  OptimizerOptions o;
  o.max_evaluations = 3000;
  o.extra_constraints = 1;
  const OptimizeResult r = optimize(two_variables(), f, o);
  ASSERT_TRUE(r.usable()) << r.message;
  EXPECT_NEAR(r.x[0], std::sqrt(50.0), 1e-3);
  EXPECT_NEAR(r.x[1], 2.0 * std::sqrt(50.0), 1e-3);
  ASSERT_EQ(r.constraints.size(), 2u);
  EXPECT_LE(r.constraints[0], 0.0);
  EXPECT_LE(r.constraints[1], 0.0);
  EXPECT_EQ(r.g, std::max(r.constraints[0], r.constraints[1]));
}

TEST(Optimizer, AWrongNumberOfConstraintValuesStopsWithAMessage) {
  auto f = [](std::span<const double> x) { return Evaluation{x[0], -1.0}; };
  OptimizerOptions o;
  o.extra_constraints = 2;
  const OptimizeResult r = optimize(two_variables(), f, o);
  EXPECT_EQ(r.status, OptimizeStatus::kObjectiveFailed);
  EXPECT_NE(r.message.find("expects 2"), std::string::npos) << r.message;
  EXPECT_EQ(r.evaluations, 1);
}

TEST(Optimizer, LatinHypercubeStageIsSeededAndStaysInTheBudget) {
  int calls = 0;
  auto f = [&calls](std::span<const double> x) {
    ++calls;
    return product_problem(x);
  };
  OptimizerOptions o;
  o.global = GlobalAlgorithm::kLatinHypercube;
  o.global_fraction = 0.3;
  o.max_evaluations = 800;
  o.seed = 9;
  const OptimizeResult a = optimize(two_variables(), f, o);
  EXPECT_LE(calls, 800);
  ASSERT_TRUE(a.usable()) << a.message;
  EXPECT_NEAR(a.f, 20.0, 1e-3);
  EXPECT_EQ(a.stages.front().algorithm, "LATIN_HYPERCUBE");
  EXPECT_EQ(a.stages.front().evaluations, static_cast<int>(std::lround(0.3 * 799)) - 1);
  const OptimizeResult b = optimize(two_variables(), f, o);
  EXPECT_EQ(a.x, b.x);
}

TEST(Optimizer, ReportsVariablesThatSitOnABound) {
  // f increases with a and is minimal at b = 1: a goes to its lower bound.
  const std::vector<Variable> v = {{"a", 1.0, 1e3, 0.0}, {"b", 1e-3, 1e3, 0.0}};
  auto f = [](std::span<const double> x) {
    const double lb = std::log10(x[1]);
    return Evaluation{x[0] + lb * lb, -1.0, true, ""};
  };
  OptimizerOptions o;
  o.max_evaluations = 2000;
  const OptimizeResult r = optimize(v, f, o);
  ASSERT_TRUE(r.usable()) << r.message;
  EXPECT_EQ(r.on_bound[0], BoundHit::kLower);
  EXPECT_EQ(r.on_bound[1], BoundHit::kNone);
  EXPECT_NEAR(r.x[1], 1.0, 1e-2);
}

struct Logged {
  std::vector<double> x;
  Evaluation e;
};

TEST(Optimizer, InfeasibleStartReturnsTheBestFeasiblePointSeenNotNloptsLast) {
  // Feasible only for x <= 10, f decreasing in x, and a trap: at x > 500 f is far lower but
  // infeasible. Start infeasible at x = 900.
  std::vector<Logged> log;
  auto f = [&log](std::span<const double> x) {
    Evaluation e{-std::log(x[0]) + (x[0] > 500 ? -100.0 : 0.0), x[0] / 10.0 - 1.0, true, ""};
    log.push_back({{x.begin(), x.end()}, e});
    return e;
  };
  for (GlobalAlgorithm g : {GlobalAlgorithm::kNone, GlobalAlgorithm::kIsres}) {
    log.clear();
    OptimizerOptions o;
    o.max_evaluations = 400;
    o.global = g;
    const OptimizeResult r = optimize({{"x", 1.0, 1e3, 900.0}}, f, o);
    ASSERT_TRUE(r.feasible) << r.message;
    EXPECT_LE(r.g, 0.0);
    EXPECT_GT(r.f, -50.0);  // never the infeasible trap
    double best = INFINITY;
    for (const Logged& l : log) {
      if (l.e.g <= 0.0) best = std::min(best, l.e.f);
    }
    EXPECT_EQ(r.f, best);
    EXPECT_NEAR(r.x[0], 10.0, 1e-3);
  }
}

TEST(Optimizer, NoFeasiblePointIsReportedWithTheLeastInfeasiblePoint) {
  auto f = [](std::span<const double> x) { return Evaluation{x[0], 1.0 + x[0], true, ""}; };
  OptimizerOptions o;
  o.max_evaluations = 300;
  const OptimizeResult r = optimize({{"x", 1.0, 1e3, 0.0}}, f, o);
  EXPECT_EQ(r.status, OptimizeStatus::kNoFeasiblePoint);
  EXPECT_FALSE(r.feasible);
  EXPECT_FALSE(r.usable());
  EXPECT_NEAR(r.x[0], 1.0, 1e-3);
  EXPECT_NE(r.message.find("no feasible point"), std::string::npos) << r.message;
}

TEST(Optimizer, ThrowingObjectiveBecomesAStatusWithItsMessage) {
  for (GlobalAlgorithm g :
       {GlobalAlgorithm::kIsres, GlobalAlgorithm::kAuglagDirectL, GlobalAlgorithm::kAuglagCrs2,
        GlobalAlgorithm::kLatinHypercube, GlobalAlgorithm::kNone}) {
    int calls = 0;
    auto f = [&calls](std::span<const double> x) {
      if (++calls == 25) throw std::runtime_error("model blew up");
      return product_problem(x);
    };
    OptimizerOptions o;
    o.max_evaluations = 1000;
    o.global = g;
    const OptimizeResult r = optimize(two_variables(), f, o);
    EXPECT_EQ(r.status, OptimizeStatus::kObjectiveFailed);
    EXPECT_NE(r.message.find("model blew up"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("x = "), std::string::npos) << r.message;
    EXPECT_EQ(calls, 25);  // nothing is evaluated after the failure
    EXPECT_EQ(r.evaluations, 25);
    EXPECT_FALSE(r.usable());
  }
}

TEST(Optimizer, FailedAndNonFiniteEvaluationsArePenalisedNeverNan) {
  // "Unstable" (not ok) for x > 100, NaN objective for 50 < x < 60.
  auto f = [](std::span<const double> x) {
    if (x[0] > 100.0) return Evaluation{0.0, 0.0, false, "unstable"};
    if (x[0] > 50.0 && x[0] < 60.0) return Evaluation{NAN, 0.0, true, ""};
    return Evaluation{-x[0], -1.0, true, ""};
  };
  OptimizerOptions o;
  o.max_evaluations = 600;
  const OptimizeResult r = optimize({{"x", 1.0, 1e4, 0.0}}, f, o);
  ASSERT_TRUE(r.usable()) << r.message;
  EXPECT_TRUE(std::isfinite(r.f));
  EXPECT_LE(r.x[0], 100.0);
  EXPECT_NEAR(r.x[0], 100.0, 0.5);
  EXPECT_GT(r.failed_evaluations, 0);
  EXPECT_NE(r.first_failure.find("unstable"), std::string::npos) << r.first_failure;
}

TEST(Optimizer, SameSeedGivesIdenticalResultsOnAnyThread) {
  OptimizerOptions o;
  o.max_evaluations = 1500;
  o.seed = 42;
  const OptimizeResult a = optimize(two_variables(), product_problem, o);
  OptimizeResult b, c;
  std::thread tb([&] { b = optimize(two_variables(), product_problem, o); });
  std::thread tc([&] { c = optimize(two_variables(), product_problem, o); });
  tb.join();
  tc.join();
  for (const OptimizeResult* r : {&b, &c}) {
    EXPECT_EQ(r->x, a.x);
    EXPECT_EQ(r->f, a.f);
    EXPECT_EQ(r->evaluations, a.evaluations);
  }
}

TEST(Optimizer, EvaluationBudgetIsNeverExceeded) {
  for (GlobalAlgorithm g :
       {GlobalAlgorithm::kIsres, GlobalAlgorithm::kAuglagDirectL, GlobalAlgorithm::kAuglagCrs2,
        GlobalAlgorithm::kLatinHypercube, GlobalAlgorithm::kNone}) {
    for (int budget : {10, 57, 400}) {
      int calls = 0;
      auto f = [&calls](std::span<const double> x) {
        ++calls;
        return product_problem(x);
      };
      OptimizerOptions o;
      o.max_evaluations = budget;
      o.global = g;
      o.xtol_abs = 1e-15;
      o.ftol_rel = 1e-15;
      const OptimizeResult r = optimize(two_variables(), f, o);
      EXPECT_LE(calls, budget);
      EXPECT_EQ(r.evaluations, calls);
    }
  }
}

TEST(Optimizer, BadOptionsAndBoundsAreRejectedBeforeAnyEvaluation) {
  int calls = 0;
  auto f = [&calls](std::span<const double> x) {
    ++calls;
    return product_problem(x);
  };
  OptimizerOptions o;
  o.max_evaluations = 0;
  try {
    optimize(two_variables(), f, o);
    FAIL() << "no error";
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("max_evaluations = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(optimize({{"R", 0.0, 1.0, 0.0}}, f, {}), runtime::OptionError);
  EXPECT_THROW(optimize({{"R", 2.0, 1.0, 0.0}}, f, {}), runtime::OptionError);
  EXPECT_THROW(optimize({{"R", 1.0, 2.0, 5.0}}, f, {}), runtime::OptionError);
  OptimizerOptions nan;
  nan.global_fraction = NAN;
  EXPECT_THROW(optimize(two_variables(), f, nan), runtime::OptionError);
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace hisnet::optimization

namespace hisnet::optimization {
namespace {

// product_problem with its gradient: d(x + y) = (1, 1), d(1 - x y / 100) = (-y, -x) / 100.
Evaluation product_problem_with_gradient(std::span<const double> x) {
  Evaluation e = product_problem(x);
  e.df = {1.0, 1.0};
  e.dg = {-x[1] / 100.0, -x[0] / 100.0};
  return e;
}

TEST(OptimizerGradient, SlsqpAndCcsaqFindTheOptimumWithExactGradients) {
  for (LocalAlgorithm l : {LocalAlgorithm::kSlsqp, LocalAlgorithm::kCcsaq}) {
    OptimizerOptions o;
    o.max_evaluations = 600;
    o.global = GlobalAlgorithm::kLatinHypercube;
    o.local = l;
    o.evaluate_with_gradient = product_problem_with_gradient;
    const OptimizeResult r = optimize(two_variables(), product_problem, o);
    ASSERT_TRUE(r.feasible) << r.message;
    EXPECT_NEAR(r.f, 20.0, 1e-4) << static_cast<int>(l) << ": " << r.message;
    const bool named = std::any_of(r.stages.begin(), r.stages.end(), [&](const StageReport& s) {
      return s.algorithm.find(l == LocalAlgorithm::kSlsqp ? "LD_SLSQP" : "LD_CCSAQ") == 0;
    });
    EXPECT_TRUE(named) << "the local stages are the gradient solver's";
  }
}

TEST(OptimizerGradient, EpigraphPartsAndExtraConstraintsCarryTheirGradients) {
  // min max(x, y) s.t. x y >= 100 and y >= 2 x: optimum y = 2 x, x y = 100, f = y = sqrt(200).
  auto f = [](std::span<const double> x) {
    Evaluation e{
        std::max(x[0], x[1]), 1.0 - x[0] * x[1] / 100.0, true, "", {2.0 * x[0] / x[1] - 1.0}};
    e.f_parts = {x[0], x[1]};
    return e;
  };
  auto fg = [&](std::span<const double> x) {
    Evaluation e = f(x);
    e.df_parts = {{1.0, 0.0}, {0.0, 1.0}};
    e.dg = {-x[1] / 100.0, -x[0] / 100.0};
    e.dg_extra = {{2.0 / x[1], -2.0 * x[0] / (x[1] * x[1])}};
    return e;
  };
  OptimizerOptions o;
  o.max_evaluations = 800;
  o.global = GlobalAlgorithm::kLatinHypercube;
  o.local = LocalAlgorithm::kSlsqp;
  o.objective_parts = 2;
  o.extra_constraints = 1;
  o.evaluate_with_gradient = fg;
  const OptimizeResult r = optimize(two_variables(), f, o);
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_NEAR(r.f, std::sqrt(200.0), 1e-5) << r.message;
}

TEST(OptimizerGradient, AGradientSolverWithoutGradientsIsAClearError) {
  OptimizerOptions o;
  o.local = LocalAlgorithm::kSlsqp;
  try {
    optimize(two_variables(), product_problem, o);
    FAIL() << "expected OptionError";
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("evaluate_with_gradient"), std::string::npos) << e.what();
  }
}

TEST(OptimizerGradient, AGradientOfTheWrongShapeStopsWithAMessage) {
  OptimizerOptions o;
  o.max_evaluations = 300;
  o.global = GlobalAlgorithm::kLatinHypercube;
  o.local = LocalAlgorithm::kSlsqp;
  o.evaluate_with_gradient = [](std::span<const double> x) {
    Evaluation e = product_problem(x);
    e.df = {1.0};  // one entry for two variables
    e.dg = {0.0, 0.0};
    return e;
  };
  const OptimizeResult r = optimize(two_variables(), product_problem, o);
  EXPECT_EQ(r.status, OptimizeStatus::kObjectiveFailed);
  EXPECT_NE(r.message.find("wrong shape"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace hisnet::optimization

namespace hisnet::optimization {
namespace {

TEST(OptimizerGradient, AFailedGradientRunEndsTheRunNotTheOptimisation) {
  // Gradients unrelated to the values: SLSQP's line search cannot make progress and NLopt
  // returns its generic failure. The best point seen stands; the status is not an NLopt failure.
  OptimizerOptions o;
  o.max_evaluations = 400;
  o.global = GlobalAlgorithm::kLatinHypercube;
  o.local = LocalAlgorithm::kSlsqp;
  o.evaluate_with_gradient = [](std::span<const double> x) {
    Evaluation e = product_problem(x);
    e.df = {1e6, -1e6};
    e.dg = {0.0, 0.0};
    return e;
  };
  const OptimizeResult r = optimize(two_variables(), product_problem, o);
  EXPECT_EQ(r.status, OptimizeStatus::kRoundoffLimited) << r.message;
  EXPECT_TRUE(r.usable()) << r.message;
  EXPECT_TRUE(r.feasible);
  EXPECT_LT(r.f, 40.0);  // the global stage's best feasible point, at least
  const bool failed_run = std::any_of(r.stages.begin(), r.stages.end(), [](const StageReport& s) {
    return s.algorithm.rfind("LD_SLSQP", 0) == 0 && s.result == "FAILURE";
  });
  EXPECT_TRUE(failed_run) << "the test needs a gradient run that NLopt ends with its failure";
}

}  // namespace
}  // namespace hisnet::optimization
