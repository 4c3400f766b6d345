#pragma once
/// \file
/// A local, seeded random generator for property tests. The default seed is fixed; set
/// HISNET_TEST_SEED to override it. Tests print the seed in their failure messages.

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

namespace hisnet::testing {

inline std::uint64_t test_seed(std::uint64_t fallback = 20261213) {
  if (const char* s = std::getenv("HISNET_TEST_SEED")) return std::strtoull(s, nullptr, 10);
  return fallback;
}

inline std::string seed_note(std::uint64_t seed) {
  return " (seed " + std::to_string(seed) +
         "; rerun with HISNET_TEST_SEED=" + std::to_string(seed) + ")";
}

}  // namespace hisnet::testing
