// `hisnet simulate`: one response, peak and RMS of every output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::testing::run_hisnet;
using nlohmann::json;

void expect_failure(const std::string& args, const std::string& fragment) {
  const auto r = run_hisnet(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
}

TEST(SimulateCommand, ReportsPeakAndRmsOfEveryHalfCarOutput) {
  for (const char* scenario : {"bump", "fishhook", "road"}) {
    const auto r = run_hisnet(std::string("simulate --network 'C | (R + I)' --set "
                                          "R=1e8,I=1e7,C=5e-10 --scenario ") +
                              scenario + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const json j = json::parse(r.output);
    for (const char* out :
         {"z_s", "theta", "zdd_s", "Delta_L", "Delta_R", "F_L", "F_R", "F_tL", "F_tR"}) {
      ASSERT_TRUE(j["outputs"].contains(out)) << out;
      const double peak = j["outputs"][out]["peak"], rms = j["outputs"][out]["rms"];
      EXPECT_GE(peak, rms) << scenario << " " << out;
      EXPECT_GE(rms, 0.0);
    }
    EXPECT_EQ(j["values"]["C_A"], 3.7e-10);  // the vehicle's accumulator by default
  }
}

TEST(SimulateCommand, TheFishhookRollsTheBodyAndTheBumpMostlyDoesNot) {
  const auto hook = json::parse(run_hisnet("simulate --scenario fishhook --json").output);
  const auto bump = json::parse(run_hisnet("simulate --scenario bump --json").output);
  EXPECT_GT(hook["outputs"]["theta"]["peak"].get<double>(), 0.01);  // rad
  EXPECT_GT(bump["outputs"]["F_R"]["peak"].get<double>(),
            bump["outputs"]["F_L"]["peak"].get<double>());
}

TEST(SimulateCommand, WritesTheTimeHistoriesAsCsv) {
  const fs::path csv =
      fs::temp_directory_path() / ("hisnet-sim-" + std::to_string(::getpid()) + ".csv");
  const auto r = run_hisnet("simulate --scenario bump --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t_s,z_s,theta,zdd_s,Delta_L,Delta_R,F_L,F_R,F_tL,F_tR");
  int rows = 0;
  for (std::string l; std::getline(in, l);) ++rows;
  EXPECT_EQ(rows, 1501);  // 3 s at 2 ms (the default step)
  fs::remove(csv);
}

TEST(SimulateCommand, BadScenarioAndValuesAreRejectedWithClearMessages) {
  expect_failure("simulate --scenario hill", "--scenario");
  expect_failure("simulate --network 'R + (I | C)' --set R=1e8,I=1e6,C=1e-10,Q=1 --scenario bump",
                 "Q");
  expect_failure("simulate --network 'R + I' --set R=1e8 --scenario bump", "I");
  expect_failure("simulate --network R --set R=inf --scenario bump", "finite");
  expect_failure("simulate --network R --set R=-5 --scenario bump", "--set R: -5 is out of range");
  expect_failure("simulate --scenario road --road-class Z", "Z");
  expect_failure("simulate --scenario road --road-speed 0", "--road-speed: 0 is out of range");
  expect_failure("simulate --scenario bump --bump-height 0.7", "--bump-height: 0.7");
}

TEST(SimulateCommand, HasNoCostOption) {
  // A simulation reports peaks and RMS of every output; it has no cost J to choose a norm for.
  expect_failure("simulate --scenario bump --cost rms", "--cost");
}

}  // namespace
