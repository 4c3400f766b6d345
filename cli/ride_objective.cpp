#include "cli/ride_objective.h"

#include <string_view>

#include "network/errors.h"
#include "runtime/errors.h"
#include "runtime/load_cases/rough_road.h"

namespace hisnet::cli {

namespace {

constexpr std::string_view kRoad = "road:";

}  // namespace

bool is_road_objective(const std::string& objective) { return objective.starts_with(kRoad); }

void apply_ride_objective(const std::string& objective, const std::string& road_class,
                          runtime::CostOptions& cost, const std::string& flag) {
  const bool road = is_road_objective(objective);
  const std::string output = road ? objective.substr(kRoad.size()) : objective;
  try {
    cost.output = output == "J" ? runtime::half_car::kFR : runtime::cost_output_named(output);
  } catch (const runtime::OptionError&) {
    std::string outputs;
    for (const auto o : runtime::cost_outputs()) {
      outputs += ", " + std::string(runtime::half_car::kOutputNames[o]);
    }
    throw ValueError(flag + " " + objective + ": '" + output +
                     "' is not an objective output; expected J" + outputs +
                     " (over the bump) or road:OUTPUT (its RMS on the ISO road)");
  }
  if (!road) return;
  cost.ride = runtime::RideCase::kRoughRoad;
  cost.norm = runtime::CostNorm::kRms;  // a random road has no peak: J is the RMS
  try {
    cost.road.road_class = runtime::parse_road_class(road_class);
  } catch (const runtime::OptionError& e) {
    throw ValueError("--road-class " + road_class + ": " + e.detail());
  }
}

std::string ride_objective_text(const runtime::CostOptions& cost, const std::string& corner) {
  std::string output(runtime::half_car::kOutputNames[cost.output]);
  if (!corner.empty()) {  // the full car's: the bump's corner (F_R -> F_FR, F_tR -> F_tFR, ...)
    if (output == "F_R") output = "F_" + corner;
    if (output == "F_tR") output = "F_t" + corner;
    if (output == "Delta_R") output = "Delta_" + corner;
  }
  const bool peak = cost.norm == runtime::CostNorm::kPeak;
  return (peak ? "peak |" + output + "|" : "RMS " + output) + " over " +
         runtime::ride_case_description(cost);
}

}  // namespace hisnet::cli
