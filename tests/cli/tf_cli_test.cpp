#include <gtest/gtest.h>

#include <unistd.h>

#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace {

using hisnet::testing::run_hisnet;

void expect_failure(const std::string& args, const std::string& fragment) {
  const auto r = run_hisnet(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
}

TEST(TfCommand, EvalOfTheBenchmarkGivesAComplexValueAndCoefficients) {
  const auto r = run_hisnet("tf --eval 0+9.42j --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["input"], "z_rR");
  EXPECT_EQ(j["output"], "F_R");
  EXPECT_EQ(j["value"].size(), 2u);
  EXPECT_EQ(j["den"].size(), 9u);  // 8 states: degree 8
  EXPECT_GT(std::hypot(j["value"][0].get<double>(), j["value"][1].get<double>()), 1e3);
}

TEST(TfCommand, BodeGridIsLogSpacedWithMagnitudeAndPhase) {
  const auto r = run_hisnet("tf --network N17 --set R=1e8,I=1e6,C=1e-10 --bode 0.1:100:4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["bode"].size(), 4u);
  EXPECT_NEAR(j["bode"][1][0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["bode"][3][0].get<double>(), 100.0, 1e-9);
}

TEST(TfCommand, StaticRollGainFromTheCommandLine) {
  // theta/M_x at s = 0 is the static roll compliance (positive: M_x and theta share a sign).
  const auto r = run_hisnet("tf --output theta --input M_x --eval 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_GT(j["value"][0].get<double>(), 0.0);
  EXPECT_NEAR(j["value"][1].get<double>(), 0.0, 1e-18);
}

TEST(TfCommand, ClosedFormHasSymbolicCoefficients) {
  const auto r = run_hisnet("tf --network 'R | I' --output theta --input M_x --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NE(j["den"][0].get<std::string>().find("k_tL"), std::string::npos);
  EXPECT_NE(j["num"][0].get<std::string>().find("C_A"), std::string::npos);
}

TEST(TfCommand, ClosedFormOfTheBenchmarkWritesItsResistanceAsRa) {
  // The benchmark's role (R takes the vehicle's R_a) shows in its closed form; N1, the same
  // network as a candidate, keeps its element R.
  const auto bench = run_hisnet("tf --network R --output theta --input M_x --json");
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  const auto n1 = run_hisnet("tf --network N1 --output theta --input M_x --json");
  ASSERT_EQ(n1.exit_code, 0) << n1.output;
  const std::string b = nlohmann::json::parse(bench.output)["den"][1].get<std::string>();
  const std::string c = nlohmann::json::parse(n1.output)["den"][1].get<std::string>();
  EXPECT_NE(b.find("R_a"), std::string::npos) << b;
  EXPECT_EQ(c.find("R_a"), std::string::npos) << c;
}

TEST(TfCommand, NetworkOutsideGeneratedIsCompiledOnDemand) {
  setenv("HISNET_JIT_CACHE", "/tmp/hisnet-cli-tests-jit", 1);
  const auto r = run_hisnet(
      "tf --network 'R1 + (I | C) + R2' --set R1=1e8,R2=1e7,I=1e6,C=1e-10 --eval 0+9.42j --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["network"], "R1 + R2 + (I | C)");
}

TEST(TfCommandErrors, UnknownOutputListsTheNames) {
  expect_failure("tf --output F_X --eval 1j", "unknown output 'F_X'; expected one of: z_s theta");
}
TEST(TfCommandErrors, MissingElementValue) {
  expect_failure("tf --network N17 --set R=1e8,I=1e6 --eval 1j", "parameter 'C' has no value");
}
TEST(TfCommandErrors, OutOfRangeVehicleParameter) {
  expect_failure("tf --set k_L=-5 --eval 1j", "k_L = -5 is out of range");
}
TEST(TfCommandErrors, BadBodeGrid) {
  expect_failure("tf --bode 10:1:5", "need 0 < FMIN < FMAX");
  expect_failure("tf --bode 1:10", "expected FMIN:FMAX:N");
}
TEST(TfCommandErrors, EvalAndBodeTogether) {
  expect_failure("tf --eval 1j --bode 1:10:3", "either --eval or --bode");
}
TEST(TfCommandErrors, UnknownNetworkElementLetter) {
  expect_failure("tf --network 'R + L' --eval 1j", "unknown element kind 'L'");
}

}  // namespace

namespace {

// A netlist in place of the accumulator-inlet resistance (`--network FILE.net`).
std::string write_netlist(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/" + name;
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

// N17, C | (R + I), written as a netlist with its values.
constexpr const char* kN17Netlist =
    "C a 0 1e-10\n"
    "R a m 1e8\n"
    "I m 0 1e6\n"
    "port P a\n";

TEST(TfNetlist, EvalEqualsTheSeriesParallelExpression) {
  setenv("HISNET_JIT_CACHE", "/tmp/hisnet-cli-tests-jit", 1);
  const auto path = write_netlist("hisnet_tf_n17.net", kN17Netlist);
  const auto a =
      run_hisnet("tf --network " + path + " --output F_R --input z_rR --eval 0+9.42j --json");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = run_hisnet(
      "tf --network 'C | (R + I)' --set R=1e8,I=1e6,C=1e-10 --output F_R --input z_rR "
      "--eval 0+9.42j --json");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto ja = nlohmann::json::parse(a.output), jb = nlohmann::json::parse(b.output);
  EXPECT_EQ(ja["network"], "netlist " + path);
  const std::complex<double> va(ja["value"][0].get<double>(), ja["value"][1].get<double>());
  const std::complex<double> vb(jb["value"][0].get<double>(), jb["value"][1].get<double>());
  EXPECT_LE(std::abs(va - vb), 1e-10 * std::abs(vb)) << a.output << "\n" << b.output;
  // --set overrides a value written in the netlist.
  const auto c = run_hisnet("tf --network " + path + " --set R=3e8 --eval 0+9.42j --json");
  const auto d =
      run_hisnet("tf --network 'C | (R + I)' --set R=3e8,I=1e6,C=1e-10 --eval 0+9.42j --json");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(nlohmann::json::parse(c.output)["value"], nlohmann::json::parse(d.output)["value"]);
}

TEST(TfNetlist, ClosedFormEqualsTheSeriesParallelExpressions) {
  setenv("HISNET_JIT_CACHE", "/tmp/hisnet-cli-tests-jit", 1);
  // R | I with its values omitted: free symbolic parameters.
  const auto path = write_netlist("hisnet_tf_r_par_i.net", "R a 0\nI a 0\nport P a\n");
  const auto a = run_hisnet("tf --network " + path + " --output theta --input M_x --json");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = run_hisnet("tf --network 'R | I' --output theta --input M_x --json");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto ja = nlohmann::json::parse(a.output), jb = nlohmann::json::parse(b.output);
  EXPECT_EQ(ja["num"], jb["num"]);
  EXPECT_EQ(ja["den"], jb["den"]);
}

TEST(TfNetlist, SimulateAcceptsANetlist) {
  setenv("HISNET_JIT_CACHE", "/tmp/hisnet-cli-tests-jit", 1);
  const auto path = write_netlist("hisnet_simulate_n17.net", kN17Netlist);
  const auto a = run_hisnet("simulate --network " + path + " --scenario bump --json");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = run_hisnet(
      "simulate --network 'C | (R + I)' --set R=1e8,I=1e6,C=1e-10 --scenario bump --json");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const double pa = nlohmann::json::parse(a.output)["outputs"]["F_R"]["peak"].get<double>();
  const double pb = nlohmann::json::parse(b.output)["outputs"]["F_R"]["peak"].get<double>();
  EXPECT_LE(std::abs(pa - pb), 1e-9 * pb);
}

TEST(TfNetlistErrors, ParseErrorNamesFileLineAndColumn) {
  const auto path = write_netlist("hisnet_tf_bad.net", "R1 a 0 1e8\nR2 a 0 oops!\nport P a\n");
  const auto r = run_hisnet("tf --network " + path + " --eval 0+9.42j");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":2:8"), std::string::npos) << r.output;
}

TEST(TfNetlistErrors, BranchNeedsExactlyOnePort) {
  const auto path =
      write_netlist("hisnet_tf_two_ports.net", "R1 a 0 1e8\nR2 b 0 1e8\nport A1 a\nport A2 b\n");
  expect_failure("tf --network " + path + " --eval 0+9.42j",
                 "a branch network needs exactly one port");
}

}  // namespace

namespace {

std::string write_vehicle(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/" + name;
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

TEST(VehicleFile, OverridesASubset) {
  const auto base = run_hisnet("tf --output theta --input M_x --eval 0 --json");
  const auto path = write_vehicle("hisnet_vehicle_ok.json", "{\"k_L\": 50000, \"k_R\": 50000}");
  const auto stiff = run_hisnet("tf --output theta --input M_x --eval 0 --json --vehicle " + path);
  ASSERT_EQ(stiff.exit_code, 0) << stiff.output;
  const double a = nlohmann::json::parse(base.output)["value"][0].get<double>();
  const double b = nlohmann::json::parse(stiff.output)["value"][0].get<double>();
  EXPECT_LT(b, a);  // stiffer springs, less roll per unit moment
}

TEST(VehicleFile, UnknownNameIsAnError) {
  const auto path = write_vehicle("hisnet_vehicle_unknown.json", "{\"k_X\": 1}");
  expect_failure("tf --eval 1j --vehicle " + path, "k_X");
}

TEST(VehicleFile, InvalidJsonNamesLineAndColumn) {
  const auto path = write_vehicle("hisnet_vehicle_bad.json", "{\n  \"k_L\": 5e4,\n  oops\n}\n");
  expect_failure("tf --eval 1j --vehicle " + path, path + ":3:");
}

}  // namespace

namespace {

TEST(DesignPhysical, ReportGainsThePhysicalStage) {
  const auto r = run_hisnet(
      "design --only N17 --budget 40 --physical --physical-budget 12 --no-plots --fresh "
      "--out /tmp/hisnet-cli-design-physical --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto start = r.output.find('{');
  ASSERT_NE(start, std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(start));
  ASSERT_TRUE(j.contains("physical")) << r.output;
  for (const char* key : {"benchmark", "optimised_benchmark", "realised"}) {
    ASSERT_TRUE(j["physical"].contains(key)) << key;
    EXPECT_GT(j["physical"][key]["J"].get<double>(), 0.0) << key;
  }
  EXPECT_TRUE(j["physical"]["realised"].contains("improvement_vs_optimised_benchmark_pct"));
  // --json: no progress lines.
  EXPECT_EQ(r.output.find(" evaluations, "), std::string::npos) << r.output;
}

}  // namespace

namespace {

// Issue 15: --threads 1 holds for the physical stage too, the realised gain carries its solver
// uncertainty (the same designs at rtol / 100), and the console and report.md show the stage's
// table with every design's flags (cavitation, tyre lift-off).
TEST(DesignPhysical, ThreadsOneIsSerialAndTheGainCarriesItsSolverUncertaintyOnScreenAndInReportMd) {
  const std::string out = "/tmp/hisnet-cli-design-physical-serial-" + std::to_string(::getpid());
  std::filesystem::remove_all(out);
  const auto r = run_hisnet(
      "design --only N17 --budget 40 --threads 1 --physical "
      "--physical-budget 12 --no-plots --out " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream report_file(out + "/report.json");
  const auto j = nlohmann::json::parse(report_file);
  const auto& p = j["physical"];
  EXPECT_EQ(p["threads"].get<int>(), 1);
  const auto& gain = p["improvement"];
  ASSERT_TRUE(gain["uncertainty_pct"].is_number()) << gain.dump();
  const double pct = gain["pct"].get<double>(), u = gain["uncertainty_pct"].get<double>();
  EXPECT_GE(u, 0.0);
  EXPECT_EQ(gain["established"].get<bool>(), pct > u) << gain.dump();
  EXPECT_EQ(gain["tight_rtol"].get<double>(), 1e-6);
  // The tighter solve moves J by a little, not by a lot.
  EXPECT_NEAR(gain["J_tight"]["realised"].get<double>(), p["realised"]["J"].get<double>(),
              0.01 * p["realised"]["J"].get<double>());
  EXPECT_NE(r.output.find("physical stage (docs/MODEL.md §9):"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("solver uncertainty"), std::string::npos) << r.output;
  // Its progress, as the network stage's: "physical stage: 1/24 evaluations, 0 s, ...".
  EXPECT_NE(r.output.find("physical stage: 1/24 evaluations"), std::string::npos) << r.output;
  std::ifstream md_file(out + "/report.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## Physical stage"), std::string::npos);
  EXPECT_NE(md.find(gain["established"].get<bool>() ? ": an improvement" : "not an improvement"),
            std::string::npos)
      << md;
  for (const char* design : {"benchmark", "optimised_benchmark", "realised"}) {
    for (const auto& flag : p[design]["flags"]) {
      EXPECT_NE(md.find(flag.get<std::string>()), std::string::npos) << flag;
      EXPECT_NE(r.output.find(flag.get<std::string>()), std::string::npos) << flag;
    }
  }
  std::filesystem::remove_all(out);
}

}  // namespace
