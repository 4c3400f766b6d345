#pragma once
/// \file
/// What identifies a result (docs/DESIGN.md, "Seeds and determinism"): the config hash a result
/// store reuses results by, and the per-candidate seed.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"
#include "study/design_options.h"

namespace hisnet::study {

/// 16 hex digits of a 64-bit FNV-1a hash of the JSON text (compact dump, keys in their order).
std::string hash_hex(const nlohmann::ordered_json& config);

/// Seed of one candidate: the global seed mixed with the candidate network's structural
/// signature (NetworkModel::signature()), so the same network has the same stream under any
/// report id and in any study.
std::uint64_t candidate_seed(std::uint64_t global_seed, const std::string& signature);

/// Config hash of one optimisation: the result format, the vehicle, every result-relevant field
/// of the options (DesignOptions::to_json without `threads`; the bounds resolved per parameter
/// of this model, so unrelated bounds do not invalidate it), the role, report id, structural
/// signature and parameters of the model, and the hashes of the results it starts from.
/// `id` empty: model.id().
std::string config_hash(const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const runtime::NetworkModel& model, const std::string& role,
                        const std::string& id = "",
                        const std::vector<std::string>& start_hashes = {});

}  // namespace hisnet::study
