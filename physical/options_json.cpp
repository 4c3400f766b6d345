// The physical options as JSON (their to_json members): every field, in declaration order, so
// the physical study's config hash covers everything that changes a result.
#include "physical/cvode_solver.h"
#include "physical/physical_cost.h"
#include "physical/realisation.h"

namespace hisnet::physical {

nlohmann::ordered_json SolverOptions::to_json() const {
  return {{"rtol", rtol},
          {"atol_factor", atol_factor},
          {"max_steps", max_steps},
          {"max_total_steps", max_total_steps},
          {"max_step", max_step},
          {"max_order", max_order},
          {"sample_step", sample_step}};
}

nlohmann::ordered_json PhysicalCostOptions::to_json() const {
  return {{"bump", bump.to_json()},
          {"fishhook", fishhook.to_json()},
          {"norm", norm == runtime::CostNorm::kPeak ? "peak" : "rms"},
          {"solver", solver.to_json()},
          {"stop_at_limit", stop_at_limit},
          {"allow_cavitation", policy.allow_cavitation},
          {"allow_lift_off", policy.allow_lift_off}};
}

nlohmann::ordered_json PartBounds::to_json() const {
  return {{"orifice_diameter", {orifice_diameter_min, orifice_diameter_max}},
          {"pipe_diameter", {pipe_diameter_min, pipe_diameter_max}},
          {"pipe_length", {pipe_length_min, pipe_length_max}},
          {"spring_rate", {spring_rate_min, spring_rate_max}},
          {"piston_area", {piston_area_min, piston_area_max}},
          {"accumulator_volume", {accumulator_volume_min, accumulator_volume_max}},
          {"precharge_ratio", {precharge_ratio_min, precharge_ratio_max}}};
}

nlohmann::ordered_json RealisationRules::to_json() const {
  return {{"pipe_resistance_share", pipe_resistance_share},
          {"parasitic_ratio", parasitic_ratio},
          {"reference_frequency", reference_frequency},
          {"piston_area", piston_area},
          {"coil_diameter", coil_diameter},
          {"bounds", bounds.to_json()}};
}

}  // namespace hisnet::physical
