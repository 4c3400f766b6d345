// `hisnet realise`: the report's shape, the files it writes, and its errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "study/design_record.h"
#include "support/folder_lock.h"
#include "tests/support/run_command.h"

namespace hisnet::testing {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           ("hisnet_realise_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

TEST(RealiseCommand, ReportsTheThreeDesignsAndWritesThePlots) {
  const auto dir = temp_dir("n17");
  const auto r = run_hisnet(
      "realise N17 --values R=3.4e8,I=2.2e8,C=5.7e-10,C_A=7.9e-10 --budget 12 --json --out " +
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  for (const char* key : {"benchmark", "optimised_benchmark", "realised"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j[key]["J"].get<double>(), 0.0);
    EXPECT_GT(j[key]["peak_roll_deg"].get<double>(), 0.0);
    // The design record's core, the same reader as the network-level study's candidates.
    const auto core = study::DesignRecord::from_json(j[key]);
    EXPECT_FALSE(core.parameters.empty()) << key;
    for (const auto& name : core.parameters) {
      EXPECT_TRUE(core.values.count(name)) << key << " " << name;
      EXPECT_FALSE(core.units.at(name).empty()) << key << " " << name;
    }
  }
  EXPECT_EQ(j["record_format"], study::kDesignRecordFormat);
  EXPECT_EQ(j["benchmark"]["role"], "benchmark");
  EXPECT_EQ(j["benchmark"]["status"], "evaluated");
  EXPECT_EQ(j["optimised_benchmark"]["role"], "optimised_benchmark");
  EXPECT_EQ(j["realised"]["role"], "realised");
  EXPECT_GT(j["realised"]["evaluations"].get<int>(), 1);
  EXPECT_FALSE(j["realised"]["config_hash"].get<std::string>().empty());
  EXPECT_EQ(study::DesignRecord::from_json(j["realised"]["start"]).role, "start");
  EXPECT_EQ(j["realised"]["network"], "C | (R + I)");
  // The optimised benchmark starts at the (feasible) benchmark, so it is never worse (up to the
  // start's round trip through the optimiser's log-scaled variables, an ulp of each value).
  EXPECT_LE(j["optimised_benchmark"]["J"].get<double>(),
            j["benchmark"]["J"].get<double>() * (1 + 1e-9));
  EXPECT_TRUE(j["optimised_benchmark"]["feasible"].get<bool>());
  EXPECT_LE(j["optimised_benchmark"]["peak_roll_deg"].get<double>(),
            j["benchmark"]["peak_roll_deg"].get<double>() * (1 + 1e-12));
  const double Job = j["optimised_benchmark"]["J"], Jr = j["realised"]["J"];
  EXPECT_NEAR(j["realised"]["improvement_vs_optimised_benchmark_pct"].get<double>(),
              100.0 * (Job - Jr) / Job, 1e-9);
  EXPECT_EQ(j["realised"]["units"]["C.piston_area"], "m^2");
  EXPECT_TRUE(j["realised"]["values"].contains("I.pipe_length"));
  EXPECT_EQ(j["benchmark"]["units"]["R_a.orifice_diameter"], "m");
  // The orifice fit figure and the assessment figures, each as PNG + SVG + CSV.
  for (const char* stem : {"orifice_fit_d_a", "physical_cost", "physical_bump", "physical_fishhook",
                           "physical_rough_road"}) {
    for (const char* ext : {".png", ".svg", ".csv"})
      EXPECT_TRUE(std::filesystem::exists(dir / (std::string(stem) + ext))) << stem << ext;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "physical.json"));
  std::filesystem::remove_all(dir);
}

TEST(RealiseCommand, AllowFlagsRelaxCavitationAndLiftOffAndAreReported) {
  const std::string base =
      "realise N17 --values R=3.4e8,I=2.2e8,C=5.7e-10,C_A=7.9e-10 --budget 10 --serial --json";
  const auto strict = run_hisnet(base);
  ASSERT_EQ(strict.exit_code, 0) << strict.output;
  const auto js = nlohmann::json::parse(strict.output.substr(strict.output.find('{')));
  EXPECT_EQ(js["limit_policy"]["allow_cavitation"], false);
  EXPECT_EQ(js["limit_policy"]["allow_lift_off"], false);
  const auto relaxed = run_hisnet(base + " --allow-cavitation --allow-lift-off");
  ASSERT_EQ(relaxed.exit_code, 0) << relaxed.output;
  const auto jr = nlohmann::json::parse(relaxed.output.substr(relaxed.output.find('{')));
  EXPECT_EQ(jr["limit_policy"]["allow_cavitation"], true);
  EXPECT_EQ(jr["limit_policy"]["allow_lift_off"], true);
  // The policy is part of the stage's settings: its records are not reused across policies.
  EXPECT_NE(jr["realised"]["config_hash"], js["realised"]["config_hash"]);
  // The coil's size is reported with the realised inertance.
  for (const char* key :
       {"I.coil_diameter", "I.device_length", "I.device_outer_diameter", "I.fluid_volume"})
    EXPECT_TRUE(js["realised"]["values"].contains(key)) << key;
}

TEST(RealiseCommand, CoilDiameterZeroRealisesAStraightPipe) {
  const auto r = run_hisnet(
      "realise N17 --values R=3.4e8,I=2.2e8,C=5.7e-10,C_A=7.9e-10 --budget 10 --serial --json "
      "--coil-diameter 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  const auto& v = j["realised"]["values"];
  EXPECT_EQ(v["I.coil_diameter"].get<double>(), 0.0);
  EXPECT_EQ(v["I.device_length"].get<double>(), v["I.pipe_length"].get<double>());
  const auto bad = run_hisnet(
      "realise N17 --values R=3.4e8,I=2.2e8,C=5.7e-10,C_A=7.9e-10 "
      "--coil-diameter -0.1");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--coil-diameter"), std::string::npos) << bad.output;
}

TEST(RealiseCommand, ACavitatingDesignIsInfeasibleAndItsGainIsNotCalledAnImprovement) {
  // At 0.4 MPa system pressure the bump draws the upper chambers to vacuum.
  const auto dir = temp_dir("cavitating");
  std::filesystem::create_directories(dir);
  const auto physical = dir / "low_pressure.json";
  std::ofstream(physical) << R"({"system_pressure": 4e5, "precharge_pressure": 3e5})";
  const std::string base =
      "realise N17 --values R=3.4e8,I=2.2e8,C=5.7e-10,C_A=7.9e-10 "
      "--budget 10 --serial --physical " +
      physical.string();
  const auto r = run_hisnet(base + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_FALSE(j["benchmark"]["feasible"].get<bool>());
  EXPECT_FALSE(j["optimised_benchmark"]["feasible"].get<bool>());
  EXPECT_FALSE(j["improvement"]["established"].get<bool>());
  bool cavitation_flag = false;
  for (const auto& f : j["benchmark"]["flags"])
    cavitation_flag |= f.get<std::string>().find("below cavitation_pressure") != std::string::npos;
  EXPECT_TRUE(cavitation_flag) << j["benchmark"]["flags"].dump();
  // The console says so in words.
  const auto text = run_hisnet(base);
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("not called an improvement"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("flag: bump: pressure fell to"), std::string::npos) << text.output;
  // Allowed, the benchmark is a design again.
  const auto allowed = run_hisnet(base + " --allow-cavitation --allow-lift-off --json");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.output;
  const auto ja = nlohmann::json::parse(allowed.output.substr(allowed.output.find('{')));
  EXPECT_TRUE(ja["benchmark"]["feasible"].get<bool>());
  std::filesystem::remove_all(dir);
}

TEST(RealiseCommand, IncompleteValuesNameTheMissingElements) {
  const auto r = run_hisnet("realise 'C | (R + I)' --values R=1e8 --budget 12");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("give every element (R, I, C)"), std::string::npos) << r.output;
}

TEST(RealiseCommand, BadBudgetIsRejectedWithItsRange) {
  const auto r = run_hisnet("realise N17 --values R=1e8,I=1e7,C=1e-10 --budget 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--budget: 3 is out of range [10, "), std::string::npos) << r.output;
}

TEST(RealiseCommand, AFolderLockedByAnotherRunIsRefusedAtOnce) {
  const auto dir = temp_dir("held");
  std::filesystem::create_directories(dir);
  std::string error;
  const auto held = support::FolderLock::try_lock(dir, error);
  ASSERT_TRUE(held) << error;
  const auto r = run_hisnet(
      "realise N17 --values R=3.4e8,I=2.2e8,C=5.7e-10,C_A=7.9e-10 "
      "--budget 12 --out " +
      dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out " + dir.string() + ": another hisnet run is using this folder"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "physical.json"));
  std::filesystem::remove_all(dir);
}

// Two realise runs on one folder: the first prints its linear-start note after it has taken
// the lock, so the second, started then, must be refused while the first finishes normally.
TEST(RealiseCommand, TwoConcurrentRunsOnOneFolderRefuseTheSecond) {
  const auto dir = temp_dir("two");
  const std::string first = std::string(HISNET_BINARY) + " realise N17 --linear-budget 60 " +
                            "--budget 12 --out " + dir.string() + " 2>&1";
  FILE* pipe = popen(first.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string first_output;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    first_output += line;
    if (first_output.find("optimising the linear network") != std::string::npos) break;
  }
  ASSERT_NE(first_output.find("optimising the linear network"), std::string::npos) << first_output;
  const auto second = run_hisnet(
      "realise N17 --values R=3.4e8,I=2.2e8,C=5.7e-10,C_A=7.9e-10 "
      "--budget 12 --out " +
      dir.string());
  while (std::fgets(line, sizeof line, pipe) != nullptr) first_output += line;
  const int status = pclose(pipe);
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("another hisnet run is using this folder"), std::string::npos)
      << second.output;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << first_output;
  EXPECT_TRUE(std::filesystem::exists(dir / "physical.json")) << first_output;
  std::filesystem::remove_all(dir);
}

TEST(RealiseCommand, AnUnusedLinearBudgetIsStillChecked) {
  const auto r = run_hisnet("realise N17 --values R=1e8,I=1e7,C=1e-10 --linear-budget -5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--linear-budget: -5"), std::string::npos) << r.output;
}

TEST(RealiseCommand, AnOutputPathThatIsAFileIsAUserError) {
  const auto r = run_hisnet("realise N17 --values R=1e8,I=1e7,C=1e-10 --out /dev/null");
  EXPECT_EQ(r.exit_code, 2) << r.output;  // was an internal error (filesystem_error)
  EXPECT_NE(r.output.find("--out /dev/null: exists and is not a directory"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace hisnet::testing
