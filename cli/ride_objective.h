#pragma once
/// \file
/// The ride objective J of `design --objective` and `pareto --objectives` (docs/MODEL.md §5.1,
/// §5.6, §5.8): an output over the bump (its peak, or with --cost rms its RMS; "J" is F_R, the
/// paper's) or `road:OUTPUT`, that output's stationary RMS on the ISO 8608 road.

#include <string>

#include "runtime/vehicle/cost_evaluator.h"

namespace hisnet::cli {

/// True for "road:OUTPUT".
bool is_road_objective(const std::string& objective);

/// Sets cost.output (and for the road cost.ride, cost.norm = RMS and the road's class from
/// `road_class`) from `objective`. Throws ValueError naming `flag` ("--objective") with the
/// accepted outputs, or --road-class for a bad class.
void apply_ride_objective(const std::string& objective, const std::string& road_class,
                          runtime::CostOptions& cost, const std::string& flag);

/// What J is, for reports: "peak |F_R| over the bump", "RMS zdd_s on the ISO 8608 class C road
/// at 20 m/s", ... On the full car (`corner` given, e.g. "FR") F_R, F_tR and Delta_R are the
/// corner's: "peak |F_FR| over the bump".
std::string ride_objective_text(const runtime::CostOptions& cost, const std::string& corner = "");

}  // namespace hisnet::cli
