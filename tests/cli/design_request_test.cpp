// DesignRequest: validated entirely before any long work; the network stage's report is written
// before the optional stages run and stays complete when one of them fails.
#include "cli/design_request.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/design_candidates.h"
#include "cli/design_run.h"
#include "network/errors.h"
#include "physical/errors.h"

namespace hisnet::cli {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("hisnet-request-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// One small candidate, a tiny budget, no gnuplot.
DesignRequest small_request(const fs::path& out) {
  DesignRequest r;
  r.networks = {"N4"};
  r.options.budget = 40;
  r.options.threads = 1;
  r.out = out;
  r.json = true;  // no progress notes on stdout/stderr
  r.plots = false;
  return r;
}

std::string validation_error(const DesignRequest& r) {
  try {
    r.validate();
  } catch (const UserError& e) {
    return e.what();
  }
  return "(valid)";
}

TEST(DesignRequest, ThePhysicalStageOptionsAreValidatedWithTheRest) {
  DesignRequest r = small_request(fresh_dir("unused"));
  r.physical.enabled = true;
  r.physical.options.budget = 5;
  r.names.add("physical.budget", "--physical-budget");
  EXPECT_EQ(validation_error(r), "--physical-budget: 5 is out of range [10, 1e7] (evaluations)");
  r.physical.enabled = false;  // the stage's options matter only when it runs
  EXPECT_EQ(validation_error(r), "(valid)");
}

TEST(DesignRequest, TheStepHasOneRangeForEveryLayer) {
  DesignRequest r = small_request(fresh_dir("unused"));
  r.names.add("cost.step", "--step");
  r.options.cost.step = 0.1;
  EXPECT_EQ(validation_error(r), "(valid)");
  r.options.cost.step = 0.5;  // (0, 1] in CostEvaluator before: now [window / 1e6, 0.1] everywhere
  EXPECT_EQ(validation_error(r), "--step: 0.5 is out of range [8e-6, 0.1] (s)");
}

TEST(DesignRequest, ElementValuesInSetAreRejectedBecauseTheStudyOptimisesThem) {
  DesignRequest r = small_request(fresh_dir("unused"));
  r.settings.element_values["R1"] = 1e8;
  EXPECT_NE(validation_error(r).find("--set R1: not a vehicle parameter"), std::string::npos);
}

TEST(DesignRequest, MaxCandidatesIsRangeChecked) {
  DesignRequest r = small_request(fresh_dir("unused"));
  r.max_candidates = 0;
  EXPECT_EQ(validation_error(r), "--max-candidates: 0 is out of range [1, 1000000]");
  r.max_candidates = 1000001;
  EXPECT_EQ(validation_error(r), "--max-candidates: 1000001 is out of range [1, 1000000]");
  r.max_candidates = 1000000;
  EXPECT_EQ(validation_error(r), "(valid)");
}

TEST(DesignRequest, AnEnumerationLargerThanMaxCandidatesIsRefusedNamingTheFlag) {
  DesignRequest r;
  r.elements = "R=1,I=1,C=1";  // 17 candidates
  r.max_candidates = 16;
  try {
    (void)candidate_models(r);
    FAIL() << "17 candidates accepted with --max-candidates 16";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("has 17 candidate networks"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("--max-candidates 17"), std::string::npos);
  }
  r.max_candidates = 17;
  EXPECT_EQ(candidate_models(r).size(), 17u);
}

TEST(DesignRequest, AFailingPhysicalStageLeavesTheNetworkStagesCompleteReport) {
  const fs::path out = fresh_dir("physical-fails");
  DesignRequest r = small_request(out);
  r.physical.enabled = true;
  DesignStages stages;
  bool stage_ran = false;
  stages.physical = [&](const PhysicalStageRequest& request) -> nlohmann::json {
    stage_ran = true;
    // The network stage's report is on disk before the stage runs.
    EXPECT_TRUE(fs::exists(request.out_dir / "report.json"));
    throw physical::SolverError("physical benchmark", 0.25, -3, "CV_ERR_FAILURE", "too much work",
                                {});
  };
  std::string message;
  try {
    run_design_request(r, stages);
  } catch (const InternalError& e) {
    message = e.what();
  }
  EXPECT_TRUE(stage_ran);
  EXPECT_NE(message.find("the physical stage failed"), std::string::npos) << message;
  EXPECT_NE(message.find("CVODE failed at t = 0.25 s"), std::string::npos) << message;
  std::ifstream in(out / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"settings", "benchmark", "optimised_benchmark", "candidates", "best"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  ASSERT_EQ(j["candidates"].size(), 1u);
  EXPECT_EQ(j["candidates"][0]["id"], "N4");
  EXPECT_NE(j["physical"]["error"].get<std::string>().find("CVODE failed"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "report.md"));
  EXPECT_TRUE(fs::exists(out / "bump.csv"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace hisnet::cli
