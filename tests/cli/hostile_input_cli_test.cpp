// The examples of issue 12's input half through the program: each hostile input ends in
// seconds with exit status 2 (or a CLI11 usage error) and a message naming the option, the
// element or the file, or with the right answer; never a crash, a hang or a silent wrong value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/test_file.h"

namespace {

using hisnet::testing::CommandResult;
using hisnet::testing::run_hisnet;

// A file of this test process's own (tests/support/test_file.h).
std::string write_temp(const std::string& name, const std::string& text) {
  return hisnet::testing::write_test_file(name, text);
}

// Runs args; expects failure (not a signal, not an internal error) with every fragment.
CommandResult expect_rejected(const std::string& args, const std::vector<std::string>& fragments) {
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = run_hisnet(args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;  // bad input; -1: a signal
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << args << "\n" << r.output;
  for (const auto& f : fragments) {
    EXPECT_NE(r.output.find(f), std::string::npos) << args << "\nwanted: " << f << "\n" << r.output;
  }
  EXPECT_LT(seconds, 30.0) << args;
  return r;
}

TEST(HostileExpression, ThirtyThousandDeepParenthesesIsAClearError) {
  const std::string deep = std::string(30000, '(') + "R" + std::string(30000, ')');
  expect_rejected("impedance '" + deep + "'", {"nested deeper than 200"});
}

TEST(HostileExpression, LongSeriesUsesTheSeriesParallelAlgebra) {
  std::string text = "R0";
  for (int i = 1; i < 15000; ++i) text += "+R" + std::to_string(i);
  const auto r = run_hisnet("impedance '" + text + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(0, 500);
  EXPECT_EQ(nlohmann::json::parse(r.output)["Z"][0][0]["den"], "1");
}

TEST(HostileNetlist, HundredThousandElementChainIsRefusedByNodeCount) {
  std::string text;
  for (int i = 0; i < 100000; ++i) {
    text += "R" + std::to_string(i) + " n" + std::to_string(i) + " " +
            (i + 1 == 100000 ? std::string("0") : "n" + std::to_string(i + 1)) + " 1\n";
  }
  const auto path = write_temp("hisnet_hostile_chain.net", text + "port P n0\n");
  expect_rejected("impedance " + path, {"100000 nodes", "limited to 16"});
}

TEST(HostileFiles, DevZeroAsNetlistOrVehicleFailsFastNamingTheCap) {
  expect_rejected("impedance /dev/zero", {"netlist file '/dev/zero'", "byte cap"});
  expect_rejected("ss --vehicle /dev/zero", {"vehicle file '/dev/zero'", "byte cap"});
}

TEST(HostileValues, HugeNetlistValuesEvaluateExactly) {
  const auto path = write_temp("hisnet_hostile_big.net", "R1 a 0 1e308\nR2 a 0 1e308\nport P a\n");
  const auto r = run_hisnet("impedance " + path + " --eval 0+1j --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_DOUBLE_EQ(j["value"][0][0][0].get<double>(), 5e307);
  EXPECT_EQ(j["value"][0][0][1].get<double>(), 0.0);
}

TEST(StrictOptions, WrappingOrSaturatingIntegersAreRejectedWithTheOption) {
  expect_rejected("enumerate --elements R=1 --limit 18446744073709551617",
                  {"--limit", "18446744073709551617", "[0, 18446744073709551615]"});
  expect_rejected("simulate --scenario bump --road-seed -1", {"--road-seed", "'-1'"});
  expect_rejected("design --seed -1 --out /nonexistent/x", {"--seed", "'-1'"});
  expect_rejected("design --seed 0x10 --out /nonexistent/x", {"--seed", "'0x10'"});
}

TEST(StrictOptions, NonFiniteOrTrailingDecimalsAreRejected) {
  expect_rejected("simulate --scenario bump --bump-height inf", {"--bump-height", "'inf'"});
  expect_rejected("simulate --scenario bump --step 2e-3x", {"--step", "'2e-3x'"});
}

TEST(StrictOptions, BodePointCountMustBeAnInteger) {
  expect_rejected("tf --bode 1:10:2.5",
                  {"--bode 1:10:2.5", "'2.5' must be an integer in [2, 100000]"});
}

TEST(StrictOptions, BodeFrequenciesOutsideEveryPoleTheModelCanHaveAreRejected) {
  expect_rejected("tf --network N17 --set R=1e8,I=1e5,C=1e-10 --bode 1:1e300:10",
                  {"--bode 1:1e300:10", "[1e-15, 1e18] Hz"});
  expect_rejected("tf --network N17 --set R=1e8,I=1e5,C=1e-10 --bode 1e-300:1:10",
                  {"--bode 1e-300:1:10", "[1e-15, 1e18] Hz"});
}

TEST(StrictOptions, DuplicateAssignmentsAreRejected) {
  expect_rejected("impedance R --set R=1,R=2 --eval 1", {"--set R: given twice"});
  expect_rejected("ss --set m_s=500 --set m_s=600", {"--set m_s: given twice"});
  const auto dup = write_temp("hisnet_hostile_dup.json", R"({"m_s": 500, "m_s": 600})");
  expect_rejected("ss --vehicle " + dup, {dup, "key 'm_s' is given twice"});
}

TEST(StrictOptions, VehicleNumberOutOfDoubleRangeIsAUserError) {
  const auto big = write_temp("hisnet_hostile_1e400.json", R"({"m_s": 1e400})");
  const auto r = expect_rejected("ss --vehicle " + big, {big, "1e400"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Messages, UnknownBuiltinIdIsNamedAsSuch) {
  expect_rejected("ss --network N99", {"--network N99: unknown built-in id", "N1..N17"});
}

TEST(Messages, RealiseValuesNamesValues) {
  expect_rejected("realise R --values R=nan --out /nonexistent/x",
                  {"--values R: 'nan' is not a number"});
}

TEST(Messages, TinyBumpSpeedBlamesTheSpeed) {
  expect_rejected("simulate --scenario bump --bump-speed 1e-300", {"--bump-speed", "1e-300"});
}

TEST(Messages, TinyStepIsARangeErrorNotBadAlloc) {
  expect_rejected("simulate --scenario bump --step 1e-9", {"--step", "is out of range"});
}

TEST(Messages, ElementCountsThatWouldOverflowAreRejected) {
  expect_rejected("enumerate --elements R=2147483647,I=2147483647,C=2",
                  {"--elements", "too large", "[0, 1000]"});
}

TEST(PhysicalRanges, MeaninglessComplianceIsRejectedNotCalledUnstable) {
  const auto r = expect_rejected("ss --network C --set C=1e-300", {"--set C: 1e-300", "m^3/Pa"});
  EXPECT_EQ(r.output.find("stable"), std::string::npos) << r.output;
}

// A bridge whose R2 (line 3, value at column 8) is numerically a short when coupled to the
// vehicle (docs/MODEL.md §4.1: R in [10, 1e15] Pa s/m^3).
std::string tiny_resistance_bridge() {
  return write_temp("hisnet_hostile_bridge.net",
                    "# a bridge between the inlet a and the reference\n"
                    "R1 a b 1e8\nR2 a c 1e-300\nR3 b 0 1e8\nR4 c 0 1e8\nR5 b c 1e8\nport P a\n");
}

TEST(StiffModels, AStiffPassiveBranchIsStableNotARightHalfPlanePole) {
  // R = 1e10, I = 0.1: a pole at -1e11 beside the body modes; unbalanced, the eigenvalue
  // iteration put a spurious pole at +23.8 and called the passive design unstable.
  const CommandResult r = run_hisnet("ss --network 'R | I' --set R=1e10,I=0.1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stable: yes"), std::string::npos) << r.output;
}

TEST(StiffModels, ALosslessResonanceBeyondPrecisionIsMarginalNotUnstable) {
  // I | C at I = 0.1, C = 1e-17 resonates at 1e9 rad/s with damping far below what double
  // precision resolves: the answer is "marginal", never "Re >= 0".
  const CommandResult r = run_hisnet("ss --network 'I | C' --set I=0.1,C=1e-17");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stable: marginal"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Re >= 0"), std::string::npos) << r.output;
}

TEST(PhysicalRanges, NetlistValuesOutOfRangeAreRejectedAtTheirPositionByTfSsSimulate) {
  const std::string path = tiny_resistance_bridge();
  const std::vector<std::string> wanted = {
      path + ":3:8: R2 = 1e-300 is out of range [10, 1e+15] (Pa s/m^3)"};
  expect_rejected("tf --network " + path + " --eval 0+1j", wanted);
  expect_rejected("ss --network " + path, wanted);
  expect_rejected("simulate --scenario bump --network " + path, wanted);
  const auto big_c = write_temp("hisnet_hostile_big_c.net", "R1 a 0 1e8\nC1 a 0  2.5\nport P a\n");
  expect_rejected("ss --network " + big_c,
                  {big_c + ":2:9: C1 = 2.5 is out of range [1e-17, 0.001] (m^3/Pa)"});
}

TEST(PhysicalRanges, ANetlistValueReplacedBySetIsNotChecked) {
  const std::string path = tiny_resistance_bridge();
  const auto r = run_hisnet("ss --network " + path + " --set R2=1e8");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_rejected("ss --network " + path + " --set R2=1", {"--set R2: 1 is out of range [10, "});
}

TEST(PhysicalRanges, ImpedanceEvaluatesAnyPositiveNetlistValue) {
  const auto r = run_hisnet("impedance " + tiny_resistance_bridge() + " --eval 0+1j --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Re-audit (issue 12's classes, fresh variations): each of these exited 0 with inf or zeros, or
// named no option or the wrong reason.
TEST(ReAudit, AFishhookTooSlowForTheBicycleModelNamesTheSpeed) {
  expect_rejected("simulate --scenario fishhook --fishhook-speed 1e-300",
                  {"--fishhook-speed", "too slow for the fishhook"});
}

TEST(ReAudit, AFishhookWindowEndingBeforeTheSteeringNamesTheDuration) {
  expect_rejected("simulate --scenario fishhook --fishhook-start 99",
                  {"--fishhook-duration", "(99, 1000] (s)"});
}

TEST(ReAudit, AnUnwritableCsvNamesTheOption) {
  expect_rejected("simulate --scenario bump --csv /proc/nope/x.csv", {"--csv /proc/nope/x.csv: "});
}

TEST(ReAudit, ADenormalSetValueSaysWhyItIsRefused) {
  expect_rejected("impedance C --set C=1e-308 --eval 1j",
                  {"--set C: '1e-308' is not a number", "2.2e-308 to 1.8e308"});
}

TEST(ReAudit, ASaturatedCatalogueCountDoesNotSuggestListingItAll) {
  const auto r = expect_rejected("enumerate --elements R=40 --limit 5 --no-impedance",
                                 {"more than 1.8e19 networks", "ask for fewer elements"});
  EXPECT_EQ(r.output.find("--limit 0"), std::string::npos) << r.output;
}

TEST(ReAudit, ACandidateGivenTwiceToOnlyIsRejected) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("hisnet_hostile_only_twice-" + std::to_string(::getpid()));
  expect_rejected("design --only N1,N1 --budget 20 --no-plots --out " + out.string(),
                  {"--only N1,N1: 'N1' is given twice"});
  std::filesystem::remove_all(out);
}

}  // namespace
