// `mpirun -np N hisnet design`: the same candidate results as one process, byte for byte
// (study/distributed.h), with one rank and with more ranks than jobs; resume after a killed
// job; a candidate that throws on a rank is reported failed and retried by the rerun; clear
// errors that end every rank.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::testing::CommandResult;
using hisnet::testing::run_hisnet;

// Open MPI refuses to run as root without these (CI containers run as root). Under `make
// sanitize` the ranks run without LeakSanitizer (ASan and UBSan stay on): Open MPI's runtime
// leaks at exit from MCA components it has already unloaded, whose frames no suppression can
// name, and LSan's stop-the-world crashes among its progress threads (docs/TESTING.md). The
// option is ignored by a build without the sanitizers.
const std::string kMpirun =
    std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + HISNET_MPIEXEC +
    " -x ASAN_OPTIONS=detect_leaks=0 --oversubscribe -n ";

// Candidates with limit links between them (N7 = R | C is a limit of N15 and N17, N9 of N16)
// and a small budget: a few seconds.
const char* kStudy = " --only N7,N9,N15,N16,N17 --budget 150 --seed 4 --no-plots --threads 1";

CommandResult run_shell(const std::string& cmd) {
  CommandResult r;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("hisnet-mpi-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Each record of runs.jsonl by id, without its wall and CPU times (the only fields that may
// differ) and the line's checksum (which covers them).
std::map<std::string, std::string> records(const fs::path& dir) {
  std::map<std::string, std::string> out;
  std::ifstream in(dir / "runs.jsonl");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("seconds");
    j.erase("cpu_seconds");
    j.erase("checksum");
    out[j.at("id").get<std::string>()] = j.dump();
  }
  return out;
}

class MpiDesign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new fs::path(fresh_dir("one-process"));
    const auto r = run_hisnet(std::string("design") + kStudy + " --out " + reference_->string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_);
    delete reference_;
  }
  static fs::path* reference_;
};
fs::path* MpiDesign::reference_ = nullptr;

TEST_F(MpiDesign, TwoAndThreeRanksGiveTheOneProcessResultsByteForByte) {
  const auto expected = records(*reference_);
  ASSERT_EQ(expected.size(), 6u);  // the optimised benchmark and five candidates
  for (int ranks : {2, 3}) {
    const fs::path dir = fresh_dir("np" + std::to_string(ranks));
    const auto r = run_shell(kMpirun + std::to_string(ranks) + " " + HISNET_BINARY + " design" +
                             kStudy + " --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(records(dir), expected) << ranks << " ranks";
    // One report, written by rank 0 only.
    EXPECT_TRUE(fs::exists(dir / "report.json"));
    fs::remove_all(dir);
  }
}

TEST_F(MpiDesign, ARerunAfterAKilledJobReusesWhatFinishedAndEndsWithTheSameResults) {
  const fs::path dir = fresh_dir("killed");
  fs::create_directories(dir);
  // Kill the whole job (SIGKILL to mpirun and the ranks) once two results are in runs.jsonl.
  const std::string log = (dir / "runs.jsonl").string();
  const auto killed = run_shell("(" + kMpirun + "2 " + HISNET_BINARY + " design" + kStudy +
                                " --out " + dir.string() +
                                " >/dev/null 2>&1 & pid=$!; for i in $(seq 1 600); do "
                                "[ -f " +
                                log + " ] && [ $(wc -l < " + log +
                                ") -ge 2 ] && break; sleep 0.02; done; "
                                "pkill -KILL -P $pid; kill -KILL $pid; wait $pid; true)");
  ASSERT_TRUE(fs::exists(log)) << killed.output;
  const auto rerun =
      run_shell(kMpirun + "2 " + HISNET_BINARY + " design" + kStudy + " --out " + dir.string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  // "(K results reused from runs.jsonl)": at least the two records present at the kill.
  const auto at = rerun.output.find(" results reused");
  ASSERT_NE(at, std::string::npos) << rerun.output;
  const auto from = rerun.output.rfind('(', at);
  EXPECT_GE(std::stoi(rerun.output.substr(from + 1, at - from - 1)), 2) << rerun.output;
  auto got = records(dir);
  EXPECT_EQ(got, records(*reference_));
  fs::remove_all(dir);
}

TEST_F(MpiDesign, OneRankGivesTheOneProcessResults) {
  const fs::path dir = fresh_dir("np1");
  const auto r =
      run_shell(kMpirun + "1 " + HISNET_BINARY + " design" + kStudy + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(records(dir), records(*reference_));
  fs::remove_all(dir);
}

TEST_F(MpiDesign, MoreRanksThanJobsFinishWithTheSameResults) {
  // Two jobs (the optimised benchmark and N7) on four ranks: the idle ranks are told to stop.
  const fs::path dir = fresh_dir("np4");
  const std::string study = " --only N7 --budget 150 --seed 4 --no-plots --threads 1";
  const auto r =
      run_shell(kMpirun + "4 " + HISNET_BINARY + " design" + study + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto got = records(dir);
  const auto expected = records(*reference_);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got.at("N7"), expected.at("N7"));  // N7 has no limit among the reference's
  EXPECT_EQ(got.at("optimised_benchmark"), expected.at("optimised_benchmark"));
  fs::remove_all(dir);
}

TEST_F(MpiDesign, ACandidateThatThrowsOnARankIsReportedFailedAndTheStudyContinues) {
  // The test hook (study/study_job.h) makes N9 throw on whichever rank computes it.
  const fs::path dir = fresh_dir("throws");
  const auto r = run_shell(kMpirun + "2 -x HISNET_TEST_FAIL_CANDIDATES=N9 " + HISNET_BINARY +
                           " design" + kStudy + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("failed: 1 candidate (N9)"), std::string::npos) << r.output;
  std::ifstream in(dir / "report.json");
  const auto report = nlohmann::json::parse(in);
  int failed = 0;
  for (const auto& c : report.at("candidates")) {
    if (c.at("status") != "failed") continue;
    ++failed;
    EXPECT_EQ(c.at("id"), "N9");
    EXPECT_NE(c.at("message").get<std::string>().find("fault injected"), std::string::npos);
  }
  EXPECT_EQ(failed, 1);
  const auto got = records(dir);
  const auto expected = records(*reference_);
  for (const char* id : {"N7", "N15"}) EXPECT_EQ(got.at(id), expected.at(id)) << id;
  // The rerun (no fault) retries N9 and N16 and N17, which started without it: all as one
  // process.
  const auto rerun =
      run_shell(kMpirun + "2 " + HISNET_BINARY + " design" + kStudy + " --out " + dir.string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(records(dir), expected);
  fs::remove_all(dir);
}

TEST(MpiDesignErrors, ABadOptionEndsEveryRankWithTheMessage) {
  const auto r = run_shell(kMpirun + "2 " + HISNET_BINARY + " design --budget -3 --out " +
                           fresh_dir("bad").string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--budget"), std::string::npos) << r.output;
}

TEST(MpiDesignErrors, OtherCommandsAreRefusedUnderMpirun) {
  const auto r = run_shell(kMpirun + "2 " + HISNET_BINARY + " tf N17");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("only `hisnet design` runs across MPI ranks"), std::string::npos)
      << r.output;
}

}  // namespace
