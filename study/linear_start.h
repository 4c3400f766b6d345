#pragma once
/// \file
/// The linear optimum a realisation starts from, when the caller has none (`hisnet realise`
/// without --values): the network-stage study (study/design_study.h, optimise_candidate) for
/// this one candidate — minimise J = peak |F_R| over the bump subject to peak |θ| over the
/// fishhook <= the *network* benchmark's, element values and C_A in log space (docs/MODEL.md §7).

#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::study {

struct LinearStart {
  std::map<std::string, double> values;  ///< element values and C_A
  double J = 0.0;                        ///< N
  double peak_roll = 0.0;                ///< rad
  double J_benchmark = 0.0;              ///< network benchmark's J (N)
  double roll_benchmark = 0.0;           ///< network benchmark's peak roll (rad)
  nlohmann::json optimisation;           ///< status, evaluations, bounds hit
};

LinearStart optimise_linear_network(const runtime::NetworkModel& model,
                                    const runtime::VehicleParameters& vehicle, int budget = 3000,
                                    std::uint64_t seed = 1);

}  // namespace hisnet::study
