#include "runtime/optimization/optimizer_presets.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace hisnet::optimization {
namespace {

TEST(OptimizerPresets, AStartSetSamplesHalfItsBudgetThenPolishesSixStartsWithSlsqp) {
  const OptimizerOptions o = presets::design_start_set();
  EXPECT_EQ(o.global, GlobalAlgorithm::kLatinHypercube);
  EXPECT_EQ(o.global_fraction, 0.5);
  EXPECT_EQ(o.local, LocalAlgorithm::kSlsqp);
  EXPECT_EQ(o.local_starts, 6);
  EXPECT_EQ(o.start_separation, 0.15);
  EXPECT_EQ(o.local_initial_step, 0.1);
  EXPECT_EQ(o.xtol_abs, 1e-5);
  EXPECT_EQ(o.ftol_rel, 1e-7);
  EXPECT_NO_THROW(o.validate());
}

TEST(OptimizerPresets, TheLinearStartUsesTheDesignStartSets) {
  EXPECT_EQ(presets::linear_network_start().to_json(), presets::design_start_set().to_json());
}

TEST(OptimizerPresets, ThePhysicalDesignIsTheDefaultOptimiserWithinTheStagesLimits) {
  const OptimizerOptions o = presets::physical_design(900, 30.0, 5);
  OptimizerOptions expected;
  expected.max_evaluations = 900;
  expected.max_seconds = 30.0;
  expected.seed = 5;
  EXPECT_EQ(o.to_json(), expected.to_json());
  EXPECT_EQ(o.global, GlobalAlgorithm::kIsres);
  EXPECT_EQ(o.local, LocalAlgorithm::kCobyla);
}

}  // namespace
}  // namespace hisnet::optimization
