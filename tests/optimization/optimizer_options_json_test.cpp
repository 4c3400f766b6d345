#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/optimizer_presets.h"

namespace hisnet::optimization {
namespace {

/// One change of every data member that affects results, named by its to_json key. A field added
/// to OptimizerOptions must get a row here (the field count below fails to compile otherwise).
struct Mutation {
  const char* key;
  std::function<void(OptimizerOptions&)> change;
};

std::vector<Mutation> mutations() {
  return {
      {"max_evaluations", [](OptimizerOptions& o) { o.max_evaluations += 1; }},
      {"max_seconds", [](OptimizerOptions& o) { o.max_seconds *= 2; }},
      {"seed", [](OptimizerOptions& o) { o.seed += 1; }},
      {"global", [](OptimizerOptions& o) { o.global = GlobalAlgorithm::kAuglagCrs2; }},
      {"local", [](OptimizerOptions& o) { o.local = LocalAlgorithm::kCcsaq; }},
      {"global_fraction", [](OptimizerOptions& o) { o.global_fraction /= 2; }},
      {"local_starts", [](OptimizerOptions& o) { o.local_starts += 1; }},
      {"use_full_budget", [](OptimizerOptions& o) { o.use_full_budget = !o.use_full_budget; }},
      {"start_separation", [](OptimizerOptions& o) { o.start_separation /= 2; }},
      {"local_initial_step", [](OptimizerOptions& o) { o.local_initial_step /= 2; }},
      {"xtol_abs", [](OptimizerOptions& o) { o.xtol_abs /= 2; }},
      {"ftol_rel", [](OptimizerOptions& o) { o.ftol_rel /= 2; }},
      {"feasibility_tolerance", [](OptimizerOptions& o) { o.feasibility_tolerance += 1e-6; }},
      {"penalty_weight", [](OptimizerOptions& o) { o.penalty_weight *= 2; }},
      {"failure_objective", [](OptimizerOptions& o) { o.failure_objective *= 2; }},
      {"failure_constraint", [](OptimizerOptions& o) { o.failure_constraint *= 2; }},
      {"bound_tolerance", [](OptimizerOptions& o) { o.bound_tolerance /= 2; }},
      {"isres_population", [](OptimizerOptions& o) { o.isres_population += 7; }},
      {"extra_constraints", [](OptimizerOptions& o) { o.extra_constraints += 1; }},
      {"objective_parts", [](OptimizerOptions& o) { o.objective_parts += 2; }},
      {"start_points",
       [](OptimizerOptions& o) {
         o.start_points.push_back({1.0, 2.0});
       }},
  };
}

// OptimizerOptions has this many data members; evaluate_with_gradient is the only one without a
// row above. Adding a field makes this binding fail to compile: serialise the field in
// OptimizerOptions::to_json, add its row, and add its name here.
constexpr std::size_t kFields = 22;
[[maybe_unused]] void field_count_check(const OptimizerOptions& o) {
  [[maybe_unused]] const auto& [a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15,
                                a16, a17, a18, a19, a20, a21, a22] = o;
}

TEST(OptimizerOptionsJson, EveryFieldButTheGradientFunctionHasAMutationAndAKey) {
  EXPECT_EQ(mutations().size(), kFields - 1);
  std::set<std::string> keys;
  const nlohmann::ordered_json j = OptimizerOptions{}.to_json();
  for (const auto& [key, value] : j.items()) keys.insert(key);
  std::set<std::string> mutated;
  for (const Mutation& m : mutations()) mutated.insert(m.key);
  EXPECT_EQ(keys, mutated);
}

TEST(OptimizerOptionsJson, ChangingAnyFieldChangesItsKeyAndNoOther) {
  const OptimizerOptions base = presets::design_start_set();
  const nlohmann::ordered_json before = base.to_json();
  for (const Mutation& m : mutations()) {
    OptimizerOptions changed = base;
    m.change(changed);
    const nlohmann::ordered_json after = changed.to_json();
    EXPECT_NE(after.dump(), before.dump()) << m.key << " is not serialised";
    for (const auto& [key, value] : before.items()) {
      if (key == m.key) {
        EXPECT_NE(after.at(key), value) << key;
      } else {
        EXPECT_EQ(after.at(key), value) << "changing " << m.key << " changed " << key;
      }
    }
  }
}

TEST(OptimizerOptionsJson, TheGradientFunctionIsNotPartOfTheIdentity) {
  OptimizerOptions o = presets::design_start_set();
  const std::string before = o.to_json().dump();
  o.evaluate_with_gradient = [](std::span<const double>) { return Evaluation{}; };
  EXPECT_EQ(o.to_json().dump(), before);
}

// The design study's config hash before to_json (design.cpp optimizer_json, frozen here): its
// keys come first in to_json, in this order and with these values, so hashes built from
// to_json without the later keys stay what they were.
nlohmann::ordered_json design_hash_optimizer_json(const OptimizerOptions& o) {
  return {{"max_seconds", o.max_seconds},
          {"global", static_cast<int>(o.global)},
          {"local", static_cast<int>(o.local)},
          {"global_fraction", o.global_fraction},
          {"local_starts", o.local_starts},
          {"use_full_budget", o.use_full_budget},
          {"start_separation", o.start_separation},
          {"local_initial_step", o.local_initial_step},
          {"xtol_abs", o.xtol_abs},
          {"ftol_rel", o.ftol_rel},
          {"feasibility_tolerance", o.feasibility_tolerance},
          {"penalty_weight", o.penalty_weight},
          {"failure_objective", o.failure_objective},
          {"failure_constraint", o.failure_constraint},
          {"bound_tolerance", o.bound_tolerance},
          {"isres_population", o.isres_population}};
}

TEST(OptimizerOptionsJson, StartsWithTheDesignHashsKeysAndValues) {
  for (const OptimizerOptions& o :
       {OptimizerOptions{}, presets::design_start_set(), presets::physical_design(900, 30.0, 5)}) {
    nlohmann::ordered_json j = o.to_json();
    for (const char* later :
         {"max_evaluations", "seed", "extra_constraints", "objective_parts", "start_points"}) {
      ASSERT_TRUE(j.contains(later)) << later;
      j.erase(later);
    }
    EXPECT_EQ(j.dump(), design_hash_optimizer_json(o).dump());
  }
}

}  // namespace
}  // namespace hisnet::optimization
