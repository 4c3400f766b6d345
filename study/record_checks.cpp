#include "study/record_checks.h"

#include <cmath>

#include "study/candidate_result.h"

namespace hisnet::study {

namespace {

// "" when record[key] is a finite number (or null, when `null_ok`), else why not.
std::string number_problem(const nlohmann::json& record, const char* key, bool null_ok) {
  if (!record.contains(key)) return std::string("no \"") + key + "\"";
  const auto& v = record[key];
  if (v.is_null() && null_ok) return "";
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    return std::string("\"") + key + "\" is " + v.dump() + ", not a number";
  }
  return "";
}

}  // namespace

std::string design_record_problem(const nlohmann::json& record) {
  try {
    (void)CandidateResult::from_json(record);
  } catch (const std::exception& e) {
    return std::string("wrong shape: ") + e.what();
  }
  // Non-finite results are stored as null; a feasible one must have them all.
  const bool feasible = record.at("feasible").get<bool>();
  for (const char* key : {"J", "peak_roll_deg", "constraint_margin_deg"}) {
    if (std::string why = number_problem(record, key, !feasible); !why.empty()) {
      return why + (feasible ? " (the candidate is marked feasible)" : "");
    }
  }
  for (const char* key : {"seconds", "improvement_vs_benchmark_pct"}) {
    if (std::string why = number_problem(record, key, false); !why.empty()) return why;
  }
  return "";
}

std::string physical_record_problem(const nlohmann::json& record) {
  if (!record.contains("id") || !record["id"].is_string()) return "no \"id\"";
  if (!record.contains("summary") || !record["summary"].is_object()) return "no \"summary\"";
  const auto& names = record.contains("variables") ? record["variables"] : nlohmann::json();
  const auto& x = record.contains("x") ? record["x"] : nlohmann::json();
  if (!names.is_array() || !x.is_array() || names.size() != x.size()) {
    return "\"variables\" and \"x\" are not arrays of one length";
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!names[i].is_string()) return "variable " + std::to_string(i) + " has no name";
    if (!x[i].is_number() || !std::isfinite(x[i].get<double>())) {
      return "\"x\"[" + std::to_string(i) + "] is " + x[i].dump() + ", not a number";
    }
  }
  return "";
}

}  // namespace hisnet::study
