/// \file
/// Fuzzing harness of the study's result file reader: study::ResultStore reading runs.jsonl,
/// then CandidateResult::from_json on each record it would offer for reuse, as the design
/// study does on resume. Every line it counts as skipped or of another format is one of the
/// file's non-empty lines; a record offered for reuse either decodes or is rejected with a
/// UserError (the study does not catch anything else), and a feasible one has a finite J.

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "network/errors.h"
#include "study/candidate_result.h"
#include "study/result_store.h"
#include "tests/fuzz/fuzz_harness.h"
#include "tests/fuzz/fuzz_temp_file.h"

namespace {

/// Non-empty lines, and the config_hash strings they name (as far as they parse).
struct LineSummary {
  int nonempty = 0;
  std::vector<std::string> hashes;
};

LineSummary summarise(const std::string& text) {
  LineSummary out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    ++out.nonempty;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("config_hash") && j["config_hash"].is_string()) {
      out.hashes.push_back(j["config_hash"].get<std::string>());
    }
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& file = hisnet::fuzz::FuzzTempFile::instance(".jsonl");
  file.write(data, size);
  const LineSummary lines = summarise(hisnet::fuzz::as_text(data, size));
  try {
    const hisnet::study::ResultStore store(file.path(), hisnet::study::kDesignResultFormat);
    hisnet::fuzz::fuzz_require(store.skipped_lines() + store.older_format_lines() <= lines.nonempty,
                               "skipped and older-format lines are lines of the file");
    for (const auto& hash : lines.hashes) {
      const auto record = store.find(hash);
      if (!record) continue;
      try {
        const auto result = hisnet::study::CandidateResult::from_json(*record);
        hisnet::fuzz::fuzz_require(!result.feasible || std::isfinite(result.J),
                                   "a reused feasible result has a finite J");
      } catch (const hisnet::UserError&) {
        // a stored record rejected with a message: fine
      }
    }
  } catch (const hisnet::UserError&) {
    return 0;
  }
  return 0;
}
