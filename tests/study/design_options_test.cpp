// Every field of the study's options reaches its JSON, and every field that can change a
// result reaches the config hash: adding a field without writing it fails here.
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/models/network_model.h"
#include "runtime/optimization/optimizer_presets.h"
#include "study/config_hash.h"
#include "study/design_options.h"

namespace hisnet::study {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;

struct Mutation {
  std::string field;
  std::function<void(DesignOptions&)> apply;
};

// One mutation per field of DesignOptions and of the option structs it holds (except the
// optimiser's, tested with OptimizerOptions). When a field is added, the size checks below fail:
// write the field in its to_json and add its mutation here.
std::vector<Mutation> mutations() {
  return {
      {"cost.bump.height", [](DesignOptions& o) { o.cost.bump.height *= 1.1; }},
      {"cost.bump.length", [](DesignOptions& o) { o.cost.bump.length *= 1.1; }},
      {"cost.bump.speed", [](DesignOptions& o) { o.cost.bump.speed *= 1.1; }},
      {"cost.bump.wheel", [](DesignOptions& o) { o.cost.bump.wheel = runtime::Wheel::kLeft; }},
      {"cost.bump.start_time", [](DesignOptions& o) { o.cost.bump.start_time += 0.1; }},
      {"cost.bump.duration", [](DesignOptions& o) { o.cost.bump.duration += 0.1; }},
      {"cost.fishhook.vehicle.mass", [](DesignOptions& o) { o.cost.fishhook.vehicle.mass += 1; }},
      {"cost.fishhook.vehicle.yaw_inertia",
       [](DesignOptions& o) { o.cost.fishhook.vehicle.yaw_inertia += 1; }},
      {"cost.fishhook.vehicle.front_axle_distance",
       [](DesignOptions& o) { o.cost.fishhook.vehicle.front_axle_distance += 0.01; }},
      {"cost.fishhook.vehicle.rear_axle_distance",
       [](DesignOptions& o) { o.cost.fishhook.vehicle.rear_axle_distance += 0.01; }},
      {"cost.fishhook.vehicle.front_cornering_stiffness",
       [](DesignOptions& o) { o.cost.fishhook.vehicle.front_cornering_stiffness += 1; }},
      {"cost.fishhook.vehicle.rear_cornering_stiffness",
       [](DesignOptions& o) { o.cost.fishhook.vehicle.rear_cornering_stiffness += 1; }},
      {"cost.fishhook.vehicle.speed", [](DesignOptions& o) { o.cost.fishhook.vehicle.speed += 1; }},
      {"cost.fishhook.steering_scalar",
       [](DesignOptions& o) { o.cost.fishhook.steering_scalar += 0.1; }},
      {"cost.fishhook.reference_acceleration_g",
       [](DesignOptions& o) { o.cost.fishhook.reference_acceleration_g += 0.01; }},
      {"cost.fishhook.steering_rate", [](DesignOptions& o) { o.cost.fishhook.steering_rate += 1; }},
      {"cost.fishhook.dwell", [](DesignOptions& o) { o.cost.fishhook.dwell += 0.01; }},
      {"cost.fishhook.hold", [](DesignOptions& o) { o.cost.fishhook.hold += 0.01; }},
      {"cost.fishhook.return_rate", [](DesignOptions& o) { o.cost.fishhook.return_rate += 1; }},
      {"cost.fishhook.steering_ratio",
       [](DesignOptions& o) { o.cost.fishhook.steering_ratio += 0.1; }},
      {"cost.fishhook.start_time", [](DesignOptions& o) { o.cost.fishhook.start_time += 0.1; }},
      {"cost.fishhook.acceleration_limit_g",
       [](DesignOptions& o) { o.cost.fishhook.acceleration_limit_g += 0.01; }},
      {"cost.fishhook.duration", [](DesignOptions& o) { o.cost.fishhook.duration += 0.1; }},
      {"cost.fishhook.gravity", [](DesignOptions& o) { o.cost.fishhook.gravity += 0.01; }},
      {"cost.step", [](DesignOptions& o) { o.cost.step *= 0.5; }},
      {"cost.hold", [](DesignOptions& o) { o.cost.hold = runtime::HoldOrder::kFirstOrder; }},
      {"cost.norm", [](DesignOptions& o) { o.cost.norm = runtime::CostNorm::kRms; }},
      {"cost.output", [](DesignOptions& o) { o.cost.output = runtime::half_car::kFtR; }},
      {"cost.ride",
       [](DesignOptions& o) {
         o.cost.ride = runtime::RideCase::kRoughRoad;
         o.cost.norm = runtime::CostNorm::kRms;
       }},
      {"bounds.R", [](DesignOptions& o) { o.bounds.R.upper *= 2; }},
      {"bounds.I", [](DesignOptions& o) { o.bounds.I.upper *= 2; }},
      {"bounds.C", [](DesignOptions& o) { o.bounds.C.upper *= 2; }},
      {"bounds.C_A", [](DesignOptions& o) { o.bounds.C_A.upper *= 2; }},
      {"bounds.overrides",
       [](DesignOptions& o) {
         o.bounds.overrides["R1"] = {1e6, 1e8};
       }},
      {"bound_benchmark", [](DesignOptions& o) { o.bound_benchmark = true; }},
      {"budget", [](DesignOptions& o) { o.budget += 1; }},
      {"start_sets", [](DesignOptions& o) { o.start_sets += 1; }},
      {"tolerance", [](DesignOptions& o) { o.tolerance *= 2; }},
      {"max_sets", [](DesignOptions& o) { o.max_sets += 1; }},
      {"set_evaluations", [](DesignOptions& o) { o.set_evaluations = 500; }},
      {"gradient_polish", [](DesignOptions& o) { o.gradient_polish = 5; }},
      {"seed", [](DesignOptions& o) { o.seed += 1; }},
      {"threads", [](DesignOptions& o) { o.threads = 3; }},
      {"max_pole_magnitude", [](DesignOptions& o) { o.max_pole_magnitude *= 2; }},
      {"optimizer", [](DesignOptions& o) { o.optimizer.xtol_abs *= 2; }},
      {"host_netlist", [](DesignOptions& o) { o.host_netlist = "R_Aa nA nA2 2e8\n"; }},
  };
}

// The fields each mutation list covers; a new field changes a size and fails here first.
TEST(DesignOptionsJson, TheMutationListCoversEveryFieldOfTheOptionStructs) {
  static_assert(sizeof(void*) == 8, "the field sizes below are for LP64 platforms");
  EXPECT_EQ(sizeof(runtime::BumpOptions), 6 * 8u)
      << "BumpOptions changed: write the new field in its to_json and add a mutation here";
  EXPECT_EQ(sizeof(runtime::BicycleModelOptions), 7 * 8u)
      << "BicycleModelOptions changed: write the new field in its to_json and add a mutation";
  EXPECT_EQ(sizeof(runtime::FishhookOptions), sizeof(runtime::BicycleModelOptions) + 11 * 8u)
      << "FishhookOptions changed: write the new field in its to_json and add a mutation";
  EXPECT_EQ(sizeof(runtime::RoughRoadOptions), 7 * 8u)
      << "RoughRoadOptions changed: write the new field in its to_json and add a mutation to "
         "TheRoadFieldsThatChangeJChangeTheOptionsJson";
  EXPECT_EQ(sizeof(runtime::CostOptions), sizeof(runtime::BumpOptions) +
                                              sizeof(runtime::FishhookOptions) + 3 * 8u +
                                              sizeof(runtime::RoughRoadOptions))
      << "CostOptions changed: write the new field in its to_json and add a mutation here";
  EXPECT_EQ(sizeof(DesignOptions) - sizeof(runtime::CostOptions) - sizeof(DesignBounds) -
                sizeof(optimization::OptimizerOptions) - sizeof(std::string) -
                sizeof(std::optional<optimization::FullCarCostOptions>),
            8 * 8u)
      << "DesignOptions changed: write the new field in its to_json and add a mutation here";
  EXPECT_EQ(sizeof(DesignBounds) - sizeof(std::map<std::string, ValueBounds>), 4 * 16u)
      << "DesignBounds changed: write the new field in its to_json and add a mutation here";
  EXPECT_EQ(mutations().size(), 46u);
}

// The full car's options enter the JSON only for the full car's study (half-car hashes stay),
// and then every field does.
TEST(DesignOptionsJson, TheFullCarFieldsEnterTheOptionsJsonOnlyWhenSet) {
  EXPECT_EQ(sizeof(runtime::BrakingOptions), 5 * 8u)
      << "BrakingOptions changed: write the new field in FullCarCostOptions::to_json and add a "
         "mutation here";
  EXPECT_EQ(sizeof(optimization::FullCarCostOptions), 2 * 4u + sizeof(runtime::BrakingOptions) + 8u)
      << "FullCarCostOptions changed: write the new field in its to_json and add a mutation here";
  const DesignOptions half;
  EXPECT_FALSE(half.to_json().contains("full_car"));
  DesignOptions full;
  full.full_car = optimization::FullCarCostOptions{};
  EXPECT_NO_THROW(full.validate());
  const std::string base = full.to_json().dump();
  EXPECT_NE(base, half.to_json().dump());
  using F = optimization::FullCarCostOptions;
  const std::vector<std::pair<std::string, std::function<void(F&)>>> changing{
      {"layout", [](F& o) { o.layout = optimization::FullCarLayout::kPerAxle; }},
      {"bump_corner", [](F& o) { o.bump_corner = runtime::full_car::kRL; }},
      {"deceleration_g", [](F& o) { o.braking.deceleration_g /= 2; }},
      {"start_time", [](F& o) { o.braking.start_time += 0.1; }},
      {"ramp", [](F& o) { o.braking.ramp *= 2; }},
      {"duration", [](F& o) { o.braking.duration += 1; }},
      {"gravity", [](F& o) { o.braking.gravity += 0.01; }},
      {"warp_limit", [](F& o) { o.warp_limit = 1.5; }}};
  for (const auto& [name, apply] : changing) {
    DesignOptions o = full;
    apply(*o.full_car);
    EXPECT_NE(o.to_json().dump(), base) << "full_car." << name << " is not written";
  }
  // The full car's own numbers (rear axle, inertias) reach the config hash with every field.
  EXPECT_EQ(sizeof(runtime::FullCarParameters), 19 * 8u)
      << "FullCarParameters changed: write the new field in its to_json";
  EXPECT_EQ(runtime::FullCarParameters{}.to_json().size(), 19u);
  const NetworkModel m = NetworkModel::find_builtin("R | C");
  const VehicleParameters v = VehicleParameters::defaults();
  EXPECT_NE(config_hash(v, full, m, "candidate", "N7"), config_hash(v, half, m, "candidate", "N7"));
  // A full-car host (docs/MODEL.md §3.9): its text is in the options JSON and the hash.
  DesignOptions hosted = full;
  hosted.host_netlist = "R_Aa nA nA2 2e8\n";
  EXPECT_NO_THROW(hosted.validate());
  EXPECT_NE(hosted.to_json().dump(), full.to_json().dump());
  EXPECT_NE(config_hash(v, hosted, m, "candidate", "N7"),
            config_hash(v, full, m, "candidate", "N7"));
}

// The road's options enter the JSON only when J is measured on the road, and then every field
// that changes the stationary RMS does; the seed and the window of the sampled road do not.
TEST(DesignOptionsJson, TheRoadFieldsThatChangeJChangeTheOptionsJson) {
  DesignOptions road;
  road.cost.ride = runtime::RideCase::kRoughRoad;
  road.cost.norm = runtime::CostNorm::kRms;
  const std::string base = road.to_json().dump();
  const std::vector<Mutation> changing{
      {"road_class", [](DesignOptions& o) { o.cost.road.road_class = runtime::RoadClass::kD; }},
      {"speed", [](DesignOptions& o) { o.cost.road.speed += 1; }},
      {"n_min", [](DesignOptions& o) { o.cost.road.n_min *= 2; }},
      {"n_max", [](DesignOptions& o) { o.cost.road.n_max *= 2; }},
      {"n_ref", [](DesignOptions& o) { o.cost.road.n_ref *= 2; }}};
  for (const Mutation& m : changing) {
    DesignOptions o = road;
    m.apply(o);
    EXPECT_NE(o.to_json().dump(), base) << "cost.road." << m.field << " is not written";
  }
  for (const Mutation& m :
       std::vector<Mutation>{{"seed", [](DesignOptions& o) { o.cost.road.seed += 1; }},
                             {"duration", [](DesignOptions& o) { o.cost.road.duration += 1; }}}) {
    DesignOptions o = road;
    m.apply(o);
    EXPECT_EQ(o.to_json().dump(), base) << "cost.road." << m.field << " does not change J";
  }
  DesignOptions bump;  // on the bump the road is not in the JSON: the hashes stay
  bump.cost.road.speed += 1;
  EXPECT_EQ(bump.to_json().dump(), DesignOptions().to_json().dump());
}

TEST(DesignOptionsJson, EveryFieldChangesTheOptionsJson) {
  const DesignOptions defaults;
  const std::string base = defaults.to_json().dump();
  for (const Mutation& m : mutations()) {
    DesignOptions o;
    m.apply(o);
    EXPECT_NE(o.to_json().dump(), base) << m.field << " is not written by to_json";
  }
}

TEST(DesignOptionsJson, EveryResultRelevantFieldChangesTheConfigHash) {
  const auto v = VehicleParameters::defaults();
  // N17 = C | (R + I) has an R, an I and a C, so every kind's bounds matter; R1 only to a
  // model that has it.
  const auto n17 = NetworkModel::find_builtin("N17");
  const DesignOptions defaults;
  const std::string base = config_hash(v, defaults, n17, "candidate");
  for (const Mutation& m : mutations()) {
    DesignOptions o;
    m.apply(o);
    const std::string h = config_hash(v, o, n17, "candidate");
    if (m.field == "threads" || m.field == "bounds.overrides" || m.field == "bound_benchmark") {
      EXPECT_EQ(h, base) << m.field << " cannot change this candidate's result";
    } else {
      EXPECT_NE(h, base) << m.field << " is missing from the config hash";
    }
  }
}

TEST(DesignOptionsJson, BenchmarkBoundsReachTheHashOnlyWhenTheyApplyToIt) {
  const auto v = VehicleParameters::defaults();
  const auto bench = NetworkModel::find_builtin("benchmark");
  DesignOptions narrow;
  narrow.bounds.R = {1e6, 1e9};
  const DesignOptions wide;
  EXPECT_EQ(config_hash(v, narrow, bench, "optimised_benchmark"),
            config_hash(v, wide, bench, "optimised_benchmark"));
  narrow.bound_benchmark = true;
  EXPECT_NE(config_hash(v, narrow, bench, "optimised_benchmark"),
            config_hash(v, wide, bench, "optimised_benchmark"));
}

TEST(DesignOptionsJson, TheDesignDefaultsAreTheOptimisersStartSetPreset) {
  EXPECT_EQ(design_optimizer_defaults().to_json(),
            optimization::presets::design_start_set().to_json());
  const DesignOptions design;
  EXPECT_EQ(design.optimizer.to_json(), optimization::presets::design_start_set().to_json());
}

TEST(DesignOptionsJson, ParameterKindsComeFromTheElementNamingRule) {
  EXPECT_EQ(parameter_kind("R1"), ParameterKind::kResistance);
  EXPECT_EQ(parameter_kind("I"), ParameterKind::kInertance);
  EXPECT_EQ(parameter_kind("C_2"), ParameterKind::kCompliance);
  EXPECT_EQ(parameter_kind("C_A"), ParameterKind::kAccumulator);
  EXPECT_STREQ(parameter_unit(ParameterKind::kInertance), "kg/m^4");
  EXPECT_EQ(parameter_unit("R"), "Pa s/m^3");
  EXPECT_EQ(parameter_unit("x"), "");
  EXPECT_THROW(parameter_kind("Q1"), runtime::OptionError);
  const DesignBounds bounds;
  EXPECT_THROW(bounds.for_parameter("R-1"), runtime::OptionError);
}

}  // namespace
}  // namespace hisnet::study
