// Sizing a sweep before running it (issue 14): `hisnet design --dry-run` counts candidates,
// families and the models to compile and estimates the CPU time from a few optimised samples,
// writing nothing; `hisnet compile` batch-compiles a content's models into the JIT cache, where
// the dry run and the design command then find them.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::testing::run_hisnet;

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("hisnet-sizing-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// A JIT cache of the test's own (the user's cache is never touched).
class DesignSizing : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = fresh_dir("jit");
    ::setenv("HISNET_JIT_CACHE", cache_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("HISNET_JIT_CACHE");
    fs::remove_all(cache_);
  }
  fs::path cache_;
};

TEST_F(DesignSizing, ADryRunPrintsTheCountsAndAnEstimateAndLeavesOutUntouched) {
  const fs::path out = fresh_dir("out");
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine\n";
  const auto r = run_hisnet("design --dry-run --budget 150 --threads 1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("17 candidates in 12 families"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("models to compile: 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sampled 3 candidates"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("estimate: "), std::string::npos) << r.output;
  // OUT holds what it held: no report, no runs.jsonl, no lock file.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(out);
  // A folder that does not exist is not created.
  const auto again = run_hisnet("design --dry-run --budget 150 --threads 1 --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(DesignSizing, ADryRunInJsonHasTheEstimateAndItsModel) {
  const auto r = run_hisnet("design --dry-run --json --budget 150 --threads 1 --only N1,N9,N17");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("candidates"), 3);
  ASSERT_EQ(j.at("samples").size(), 3u);
  EXPECT_EQ(j.at("samples")[0].at("variables"), 2);  // N1 = R, with C_A
  EXPECT_EQ(j.at("samples")[2].at("variables"), 4);  // N17, R I C and C_A
  EXPECT_GT(j.at("cpu_seconds").at("estimate").get<double>(), 0.0);
  EXPECT_LE(j.at("cpu_seconds").at("low").get<double>(),
            j.at("cpu_seconds").at("high").get<double>());
}

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(DesignSizing, ADryRunCountsTheStoredResultsAndEstimatesOnlyWhatIsLeft) {
  const fs::path out = fresh_dir("resume");
  const std::string common = "design --budget 150 --threads 1 --no-plots --out " + out.string();
  const auto run = run_hisnet(common + " --only N1,N9");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string before = file_text(out / "runs.jsonl");
  const auto r = run_hisnet(common + " --dry-run --json --only N1,N9,N17");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("candidates"), 3);
  EXPECT_EQ(j.at("stored"), 2);
  EXPECT_EQ(j.at("optimised_benchmark_stored"), true);
  ASSERT_EQ(j.at("samples").size(), 1u);  // only N17 is left to optimise
  EXPECT_EQ(j.at("samples")[0].at("id"), "N17");
  EXPECT_EQ(j.at("weight").get<double>(), 300.0 + 250.0 * 4);  // N17's job alone
  EXPECT_EQ(file_text(out / "runs.jsonl"), before);            // read, never written
  const auto text = run_hisnet(common + " --dry-run --only N1,N9");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("stored in runs.jsonl: 2 of 2 candidates and the optimised "
                             "benchmark"),
            std::string::npos)
      << text.output;
  EXPECT_NE(text.output.find("nothing left to optimise"), std::string::npos) << text.output;
  // --fresh would delete them: then nothing counts as stored.
  const auto fresh = run_hisnet(common + " --dry-run --json --fresh --only N1,N9,N17");
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_EQ(nlohmann::json::parse(fresh.output).at("stored"), 0);
  EXPECT_EQ(file_text(out / "runs.jsonl"), before);
  fs::remove_all(out);
}

TEST_F(DesignSizing, CompileFillsTheCacheThatTheDryRunAndTheDesignFind) {
  const std::string content = " --elements R=2,I=0,C=1";
  const auto before = run_hisnet("design --dry-run --budget 100 --threads 1" + content);
  ASSERT_EQ(before.exit_code, 0) << before.output;
  EXPECT_EQ(before.output.find("models to compile: 0"), std::string::npos) << before.output;

  const auto compiled = run_hisnet("compile --json" + content);
  ASSERT_EQ(compiled.exit_code, 0) << compiled.output;
  const auto j = nlohmann::json::parse(compiled.output.substr(compiled.output.find('{')));
  EXPECT_GT(j.at("compiled").get<int>(), 0);
  EXPECT_EQ(j.at("libraries"), 1);  // every model of the content in one library

  const auto after = run_hisnet("design --dry-run --budget 100 --threads 1" + content);
  ASSERT_EQ(after.exit_code, 0) << after.output;
  EXPECT_NE(after.output.find("models to compile: 0"), std::string::npos) << after.output;
  const auto again = run_hisnet("compile --json" + content);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(nlohmann::json::parse(again.output.substr(again.output.find('{'))).at("compiled"), 0);
}

// A compiler that fails (docs/DESIGN.md, "A candidate that fails"): the candidates whose models
// it should have built are reported failed with its message, the built-in ones are optimised,
// and a rerun with a working compiler computes the failed ones and reuses the rest.
TEST_F(DesignSizing, ACompilerThatFailsLeavesItsCandidatesFailedAndARerunComputesThem) {
  const fs::path out = fresh_dir("failing-compiler");
  const fs::path bin = fresh_dir("bin");
  fs::create_directories(bin);
  const fs::path cxx = bin / "failing-cxx";
  std::ofstream(cxx) << "#!/bin/sh\n"
                        "case \"$*\" in *--version*) exec c++ \"$@\";; esac\n"
                        "echo 'failing-cxx: simulated compiler failure' >&2\n"
                        "exit 1\n";
  fs::permissions(cxx, fs::perms::owner_all);
  const std::string args =
      "design --elements R=2,I=0,C=1 --budget 100 --threads 1 --no-plots "
      "--out " +
      out.string();
  ::setenv("CXX", cxx.c_str(), 1);
  const auto failing = run_hisnet(args);
  ::unsetenv("CXX");
  ASSERT_EQ(failing.exit_code, 0) << failing.output;
  EXPECT_NE(failing.output.find("a batch compile failed"), std::string::npos) << failing.output;
  const auto report = nlohmann::json::parse(file_text(out / "report.json"));
  int failed = 0, optimised = 0;
  for (const auto& c : report.at("candidates")) {
    const std::string id = c.at("id");
    const std::string message = c.at("message");
    // R=2,I=0,C=1 has 12 networks; R, C, R + C and R | C are built in.
    if (id == "N1" || id == "N2" || id == "N5" || id == "N6") {
      EXPECT_NE(c.at("status"), "failed") << id << ": " << message;
      ++optimised;
      continue;
    }
    EXPECT_EQ(c.at("status"), "failed") << id;
    EXPECT_NE(message.find("is unavailable: cannot compile"), std::string::npos) << message;
    EXPECT_NE(message.find("simulated compiler failure"), std::string::npos) << message;
    ++failed;
  }
  EXPECT_EQ(failed, 8);
  EXPECT_EQ(optimised, 4);
  EXPECT_NE(report.at("best"), nullptr);
  // N9 = R1 + (R2 | C) and N11 = R1 | (R2 + C) are the family N9, both without a model.
  EXPECT_EQ(report.at("families").at("without_model"), nlohmann::json::array({"N9"}));

  const auto rerun = run_hisnet(args);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  const auto again = nlohmann::json::parse(file_text(out / "report.json"));
  int reused = 0;
  for (const auto& c : again.at("candidates")) {
    EXPECT_NE(c.at("status"), "failed") << c.at("id") << ": " << c.at("message");
    reused += c.at("reused").get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(reused, 4);  // the four built-in candidates, computed by the first run
  EXPECT_TRUE(again.at("families").at("without_model").empty());
  fs::remove_all(out);
  fs::remove_all(bin);
}

TEST(EnumerateCounts, CountOnlyGivesTheNetworksAndFamiliesOfAContent) {
  const auto r = run_hisnet("enumerate --elements R=1,I=1,C=1 --accumulator --count-only");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("17 networks in 12 families"), std::string::npos) << r.output;
  // R=2,I=2,C=2, counted without listing: 1923 networks, as issue 14 says; families in series
  // with the accumulator (what hisnet design reports) 471 (issue 14's "620 families" matches
  // neither this nor the standalone context's 572).
  const auto big = run_hisnet("enumerate --elements R=2,I=2,C=2 --accumulator --count-only --json");
  ASSERT_EQ(big.exit_code, 0) << big.output;
  const auto j = nlohmann::json::parse(big.output);
  EXPECT_EQ(j.at("count"), 1923);
  EXPECT_EQ(j.at("families"), 471);
}

}  // namespace
