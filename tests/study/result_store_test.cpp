// The result store and the job runner: what a study needs to resume after an interruption.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "study/job_runner.h"
#include "study/result_store.h"

namespace hisnet::study {
namespace {

std::filesystem::path fresh_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hisnet-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir / "runs.jsonl";
}

nlohmann::ordered_json record(const std::string& hash, int value) {
  return {{"format", "test-1"}, {"config_hash", hash}, {"value", value}};
}

TEST(ResultStore, AppendedRecordsAreFoundAgainAfterReopening) {
  const auto path = fresh_file("store-reopen");
  {
    ResultStore store(path.string(), "test-1");
    store.append(record("a", 1));
    store.append(record("b", 2));
    store.append(record("a", 3));  // the last record with a hash wins
    EXPECT_EQ(store.find("a")->at("value"), 3);
  }
  ResultStore store(path.string(), "test-1");
  EXPECT_EQ(store.find("a")->at("value"), 3);
  EXPECT_EQ(store.find("b")->at("value"), 2);
  EXPECT_FALSE(store.find("c"));
  EXPECT_EQ(store.skipped_lines(), 0);
}

TEST(ResultStore, TornLinesAreSkippedAndOtherFormatsSetAside) {
  const auto path = fresh_file("store-torn");
  {
    std::ofstream out(path);
    out << ResultStore::encode_line(record("a", 1))
        << "{\"format\":\"test-0\",\"config_hash\":\"b\"}\n"
        << "[1, 2]\n"
        << "{\"format\":\"tes";  // torn by an interruption, no newline
  }
  ResultStore store(path.string(), "test-1");
  EXPECT_EQ(store.skipped_lines(), 2) << store.rejected_note();
  EXPECT_EQ(store.older_format_lines(), 1);
  EXPECT_TRUE(store.find("a"));
  EXPECT_FALSE(store.find("b"));
  store.append(record("c", 4));  // starts on a new line after the torn one
  ResultStore again(path.string(), "test-1");
  EXPECT_EQ(again.find("c")->at("value"), 4);
}

TEST(ResultStore, RecordsOfAnotherFormatCannotBeAppended) {
  ResultStore store(fresh_file("store-format").string(), "test-1");
  EXPECT_THROW(store.append({{"format", "test-2"}, {"config_hash", "a"}}), std::invalid_argument);
  EXPECT_THROW(store.append({{"format", "test-1"}}), std::invalid_argument);
}

TEST(ResultStore, AnUnwritablePathIsAnOptionErrorNamingIt) {
  try {
    ResultStore store("/proc/hisnet-no/such/dir/runs.jsonl", "test-1");
    FAIL() << "no error";
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/hisnet-no/such/dir/runs.jsonl"), std::string::npos);
  }
}

TEST(JobRunner, StoredJobsAreReusedAndTheOthersComputedAfterTheirDependencies) {
  const auto path = fresh_file("runner-resume");
  const std::vector<StudyJob> jobs{{"a", "ha", {}}, {"b", "hb", {0}}, {"c", "hc", {1}}};
  std::vector<int> results(3, 0);
  std::vector<int> order;
  JobCallbacks cb;
  cb.reuse = [&](std::size_t k, const nlohmann::json& r) {
    results[k] = r.at("value").get<int>();
    return true;
  };
  cb.compute = [&](std::size_t k) {
    for (std::size_t d : jobs[k].depends_on) EXPECT_NE(results[d], 0) << "job " << k;
    results[k] = static_cast<int>(k) + 10;
    order.push_back(static_cast<int>(k));
    return record(jobs[k].config_hash, results[k]);
  };
  int finished = 0;
  cb.finished = [&](std::size_t, bool) { ++finished; };
  {
    ResultStore store(path.string(), "test-1");
    store.append(record("ha", 42));
    const JobRunSummary s = run_jobs(jobs, 2, &store, cb);
    EXPECT_EQ(s.reused_count, 1);
    EXPECT_EQ(s.reused, (std::vector<char>{1, 0, 0}));
    EXPECT_EQ(s.threads, 2);
  }
  EXPECT_EQ(results, (std::vector<int>{42, 11, 12}));
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  EXPECT_EQ(finished, 3);
  // Everything is stored now: a second run computes nothing.
  ResultStore store(path.string(), "test-1");
  order.clear();
  const JobRunSummary s = run_jobs(jobs, 2, &store, cb);
  EXPECT_EQ(s.reused_count, 3);
  EXPECT_TRUE(order.empty());
}

TEST(JobRunner, ARecordTheStudyRefusesIsRecomputed) {
  const auto path = fresh_file("runner-refuse");
  ResultStore store(path.string(), "test-1");
  store.append(record("ha", 1));
  std::atomic<int> computed{0};
  JobCallbacks cb;
  cb.reuse = [](std::size_t, const nlohmann::json&) { return false; };
  cb.compute = [&](std::size_t) {
    ++computed;
    return record("ha", 2);
  };
  const JobRunSummary s = run_jobs({{"a", "ha", {}}}, 0, &store, cb);
  EXPECT_EQ(s.reused_count, 0);
  EXPECT_EQ(computed, 1);
}

TEST(JobRunner, TheFirstFailureStopsTheRunAndIsRethrownWithEarlierRecordsKept) {
  const auto path = fresh_file("runner-fail");
  const std::vector<StudyJob> jobs{{"a", "ha", {}}, {"b", "hb", {0}}, {"c", "hc", {1}}};
  JobCallbacks cb;
  cb.compute = [&](std::size_t k) {
    if (k == 1) throw std::runtime_error("job b failed");
    return record(jobs[k].config_hash, 1);
  };
  {
    ResultStore store(path.string(), "test-1");
    EXPECT_THROW(run_jobs(jobs, 1, &store, cb), std::runtime_error);
  }
  ResultStore store(path.string(), "test-1");
  EXPECT_TRUE(store.find("ha"));
  EXPECT_FALSE(store.find("hc"));
}

}  // namespace
}  // namespace hisnet::study
