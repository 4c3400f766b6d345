#pragma once
/// \file
/// The one record every study reports a design with: the network-level study's candidates and
/// references (candidate_result.h), the physical study's three designs (physical_study.h) and
/// `hisnet realise`'s linear start. Each writes this core first and adds its own fields after
/// it; one reader (DesignRecord::from_json) reads the core of any of them. docs/DESIGN.md,
/// "Report schema", lists the keys.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hisnet::study {

/// Version of the core's keys and meanings; report.json carries it as "record_format".
inline constexpr const char* kDesignRecordFormat = "hisnet-design-record-1";

/// JSON has no infinity: a non-finite number as null (read back as +inf by the records).
nlohmann::ordered_json finite_or_null(double v);

struct DesignRecord {
  std::string id;              ///< "benchmark", "N17", "physical_realised", ...
  std::string role;            ///< "benchmark", "optimised_benchmark", "candidate", "realised", ...
  std::string network;         ///< the branch network as text, e.g. "C | (R + I)"
  double J = 0.0;              ///< N (inf: not evaluated)
  double peak_roll_deg = 0.0;  ///< max |theta| over the fishhook, deg (inf: not evaluated)
  bool feasible = false;       ///< the roll constraint (and any part limit) holds
  /// Improvement in J, % (0 when not applicable, never NaN).
  double improvement_vs_benchmark_pct = 0.0;
  double improvement_vs_optimised_benchmark_pct = 0.0;
  std::vector<std::string> parameters;          ///< the design's values in model order
  std::map<std::string, double> values;         ///< SI value by name (inf allowed: open/short)
  std::map<std::string, std::string> units;     ///< SI unit by name, e.g. "Pa s/m^3"
  std::map<std::string, std::string> on_bound;  ///< name -> "lower", "upper", "zero", ...
  /// How the values were found: an OptimizeStatus name, "evaluated" (taken as given),
  /// "family_optimum" or "failed".
  std::string status;
  std::string message;
  int evaluations = 0;  ///< cost evaluations spent on this design
  double seconds = 0.0;
  std::uint64_t seed = 0;   ///< the optimiser's seed (0: none)
  std::string config_hash;  ///< what the result depends on (config_hash.h); may be empty

  /// The core keys, in this order: id, role, network, J, peak_roll_deg, feasible,
  /// improvement_vs_benchmark_pct, improvement_vs_optimised_benchmark_pct, parameters, values,
  /// units, on_bound, status, message, evaluations, seconds, seed, config_hash. JSON has no
  /// infinity: a non-finite J, roll or value is written as null.
  nlohmann::ordered_json to_json() const;
  /// Reads the core of any study's design record (other keys are ignored). Throws
  /// runtime::OptionError naming the key that is missing or of the wrong type.
  static DesignRecord from_json(const nlohmann::json& j);
};

}  // namespace hisnet::study
