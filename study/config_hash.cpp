#include "study/config_hash.h"

#include <cstdio>

#include "runtime/vehicle/full_car_parameters.h"
#include "study/candidate_result.h"

namespace hisnet::study {

namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::string hash_hex(const nlohmann::ordered_json& config) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(config.dump())));
  return buf;
}

std::uint64_t candidate_seed(std::uint64_t global_seed, const std::string& signature) {
  return splitmix(global_seed ^ splitmix(fnv1a(signature)));
}

std::string config_hash(const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const runtime::NetworkModel& model, const std::string& role,
                        const std::string& id, const std::vector<std::string>& start_hashes) {
  // Every field of the options except those that cannot change a result (threads) or are
  // replaced by what they resolve to for this model (the bounds).
  nlohmann::ordered_json settings = options.to_json();
  settings.erase("threads");
  settings.erase("bounds");
  settings.erase("bound_benchmark");
  // The full car's every number (its rear axle and inertias are not the vehicle's parameters).
  if (options.full_car) {
    settings["full_car"]["car"] = runtime::FullCarParameters::with_front_axle(vehicle).to_json();
  }
  nlohmann::ordered_json bounds = nlohmann::ordered_json::object();
  const DesignBounds used =
      role == "optimised_benchmark" && !options.bound_benchmark ? DesignBounds{} : options.bounds;
  for (const auto& p : model.parameters()) {
    const ValueBounds b = used.for_parameter(p);
    bounds[p] = {b.lower, b.upper};
  }
  return hash_hex({{"format", kDesignResultFormat},
                   {"vehicle", vehicle.to_json()},
                   {"options", settings},
                   {"bounds", bounds},
                   {"starts", start_hashes},
                   {"role", role},
                   {"id", id.empty() ? model.id() : id},
                   {"signature", model.signature()},
                   {"parameters", model.parameters()}});
}

}  // namespace hisnet::study
