#pragma once
/// \file
/// The shape checks (study::RecordCheck) of the two kinds of stored result: a line of
/// runs.jsonl must read back as a CandidateResult with numbers where numbers are required, a
/// line of physical_runs.jsonl must hold its design variables and their finite values. A
/// record that fails is recomputed, never used.

#include <string>

#include <nlohmann/json.hpp>

namespace hisnet::study {

/// Why a design-study record (CandidateResult::to_json) cannot be reused, or "".
std::string design_record_problem(const nlohmann::json& record);

/// Why a physical-stage record (variables, x, summary) cannot be reused, or "".
std::string physical_record_problem(const nlohmann::json& record);

}  // namespace hisnet::study
