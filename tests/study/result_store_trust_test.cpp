// runs.jsonl is not believed (issue 12): every line carries a checksum, lines that fail it or
// the study's shape check are reported by line number and recomputed, and the next append
// compacts them away.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "study/candidate_result.h"
#include "study/record_checks.h"
#include "study/result_store.h"

namespace hisnet::study {
namespace {

namespace fs = std::filesystem;

fs::path fresh_file(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("hisnet-trust-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir / "runs.jsonl";
}

nlohmann::ordered_json record(const std::string& hash, double J) {
  return {{"format", "test-1"}, {"config_hash", hash}, {"J", J}};
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

void write_lines(const fs::path& p, const std::vector<std::string>& lines, bool final_newline) {
  std::ofstream out(p, std::ios::trunc);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    out << lines[i] << (i + 1 < lines.size() || final_newline ? "\n" : "");
  }
}

std::string number_check(const nlohmann::json& r) {
  return r.at("J").is_number() ? "" : "\"J\" is " + r.at("J").dump() + ", not a number";
}

TEST(ResultStoreTrust, AForgedLineIsRejectedNamingItsLineNumber) {
  const auto path = fresh_file("forged");
  {
    ResultStore store(path.string(), "test-1");
    store.append(record("a", 3704.74));
    store.append(record("b", 3717.85));
  }
  std::vector<std::string> lines = lines_of(path);
  const std::size_t at = lines[1].find("3717.85");
  ASSERT_NE(at, std::string::npos) << lines[1];
  lines[1].replace(at, 7, "371.785");  // J / 10, the checksum left as it was
  write_lines(path, lines, true);
  ResultStore store(path.string(), "test-1");
  EXPECT_TRUE(store.find("a"));
  EXPECT_FALSE(store.find("b"));
  ASSERT_EQ(store.rejected_lines().size(), 1u);
  EXPECT_EQ(store.rejected_lines()[0].line, 2);
  EXPECT_NE(store.rejected_note().find("line 2: checksum mismatch"), std::string::npos)
      << store.rejected_note();
}

TEST(ResultStoreTrust, ALineWithoutAChecksumIsRecomputed) {
  const auto path = fresh_file("old");
  write_lines(path, {record("a", 1.0).dump()}, true);
  ResultStore store(path.string(), "test-1");
  EXPECT_FALSE(store.find("a"));
  ASSERT_EQ(store.rejected_lines().size(), 1u);
  EXPECT_NE(store.rejected_lines()[0].reason.find("no checksum"), std::string::npos);
}

TEST(ResultStoreTrust, TheShapeCheckRejectsANullWhereANumberIsRequired) {
  const auto path = fresh_file("null");
  nlohmann::ordered_json bad = record("a", 1.0);
  bad["J"] = nullptr;
  write_lines(path, {ResultStore::encode_line(bad), ResultStore::encode_line(record("b", 2.0))},
              false);
  ResultStore store(path.string(), "test-1", number_check);
  EXPECT_FALSE(store.find("a"));
  EXPECT_TRUE(store.find("b"));
  ASSERT_EQ(store.rejected_lines().size(), 1u);
  EXPECT_EQ(store.rejected_lines()[0].line, 1);
  EXPECT_NE(store.rejected_lines()[0].reason.find("not a number"), std::string::npos);
}

TEST(ResultStoreTrust, TheNextAppendCompactsRejectedAndTornLinesAway) {
  const auto path = fresh_file("compact");
  std::string forged = ResultStore::encode_line(record("b", 2.0));
  forged.replace(forged.find("2.0"), 3, "0.2");
  write_lines(path,
              {"{\"format\":\"test-1\",\"con",  // a torn line mid-file
               ResultStore::encode_line(record("a", 1.0)), forged, "{\"format\":\"tes"},
              false);
  {
    ResultStore store(path.string(), "test-1");
    EXPECT_EQ(store.skipped_lines(), 3);
    store.append(record("c", 3.0));
  }
  EXPECT_EQ(lines_of(path).size(), 2u);  // a and c only
  ResultStore again(path.string(), "test-1");
  EXPECT_EQ(again.skipped_lines(), 0);
  EXPECT_EQ(again.find("a")->at("J"), 1.0);
  EXPECT_EQ(again.find("c")->at("J"), 3.0);
  EXPECT_FALSE(again.find("a")->contains("checksum"));
}

TEST(ResultStoreTrust, AStoredRecordIsFoundWithoutItsChecksumAndResumesAfterReopening) {
  const auto path = fresh_file("resume");
  { ResultStore(path.string(), "test-1").append(record("a", 1.5)); }
  ResultStore store(path.string(), "test-1", number_check);
  ASSERT_TRUE(store.find("a"));
  EXPECT_EQ(*store.find("a"), nlohmann::json::parse(record("a", 1.5).dump()));
  EXPECT_TRUE(store.rejected_note().empty());
}

TEST(RecordChecks, AFeasibleDesignRecordNeedsANumberForJ) {
  CandidateResult r;
  r.id = "N7";
  r.network = "R | C";
  r.role = "candidate";
  r.J = 3758.45;
  r.peak_roll_deg = 3.782;
  r.constraint_margin_deg = 0.0;
  r.feasible = true;
  r.status = "converged";
  r.config_hash = "0123456789abcdef";
  nlohmann::json j = nlohmann::json::parse(r.to_json().dump());
  EXPECT_EQ(design_record_problem(j), "");
  j["J"] = nullptr;
  EXPECT_NE(design_record_problem(j).find("\"J\" is null"), std::string::npos)
      << design_record_problem(j);
  j["J"] = "3758";
  EXPECT_NE(design_record_problem(j), "");
  j.erase("J");
  EXPECT_NE(design_record_problem(j), "");
}

TEST(RecordChecks, APhysicalRecordNeedsAFiniteValueForEveryVariable) {
  nlohmann::json j = {{"id", "realised"},
                      {"variables", {"d_o", "L"}},
                      {"x", {0.004, 0.5}},
                      {"summary", nlohmann::json::object()}};
  EXPECT_EQ(physical_record_problem(j), "");
  j["x"][1] = nullptr;
  EXPECT_NE(physical_record_problem(j).find("\"x\"[1] is null"), std::string::npos);
  j["x"] = {0.004};
  EXPECT_NE(physical_record_problem(j), "");
}

}  // namespace
}  // namespace hisnet::study
