// The load cases' and the cost's options as JSON (their to_json members): every field, in
// declaration order, so a config hash covers everything that changes a result.
#include "runtime/load_cases/bicycle_model.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/vehicle/cost_evaluator.h"

namespace hisnet::runtime {

nlohmann::ordered_json BumpOptions::to_json() const {
  return {{"height", height},         {"length", length},
          {"speed", speed},           {"wheel", wheel == Wheel::kRight ? "right" : "left"},
          {"start_time", start_time}, {"duration", duration}};
}

nlohmann::ordered_json BicycleModelOptions::to_json() const {
  return {{"mass", mass},
          {"yaw_inertia", yaw_inertia},
          {"front_axle_distance", front_axle_distance},
          {"rear_axle_distance", rear_axle_distance},
          {"front_cornering_stiffness", front_cornering_stiffness},
          {"rear_cornering_stiffness", rear_cornering_stiffness},
          {"speed", speed}};
}

nlohmann::ordered_json FishhookOptions::to_json() const {
  return {{"vehicle", vehicle.to_json()},
          {"steering_scalar", steering_scalar},
          {"reference_acceleration_g", reference_acceleration_g},
          {"steering_rate", steering_rate},
          {"dwell", dwell},
          {"hold", hold},
          {"return_rate", return_rate},
          {"steering_ratio", steering_ratio},
          {"start_time", start_time},
          {"acceleration_limit_g", acceleration_limit_g},
          {"duration", duration},
          {"gravity", gravity}};
}

nlohmann::ordered_json RoughRoadOptions::to_json() const {
  return {{"road_class", static_cast<int>(road_class)},
          {"speed", speed},
          {"duration", duration},
          {"seed", seed},
          {"n_min", n_min},
          {"n_max", n_max},
          {"n_ref", n_ref}};
}

nlohmann::ordered_json CostOptions::to_json() const {
  nlohmann::ordered_json j = {{"bump", bump.to_json()},
                              {"fishhook", fishhook.to_json()},
                              {"step", step},
                              {"hold", static_cast<int>(hold)},
                              {"norm", norm == CostNorm::kPeak ? "peak" : "rms"}};
  // Only when it is not the paper's F_R: every study of F_R keeps its config hashes.
  if (output != half_car::kFR) j["output"] = std::string(half_car::kOutputNames[output]);
  // Likewise only for the road: bump studies keep their hashes. Seed and duration are left out:
  // the stationary RMS does not depend on them.
  if (ride == RideCase::kRoughRoad) {
    nlohmann::ordered_json r = road.to_json();
    r.erase("seed");
    r.erase("duration");
    j["ride"] = "rough_road";
    j["road"] = r;
  }
  return j;
}

}  // namespace hisnet::runtime
