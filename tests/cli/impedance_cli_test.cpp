#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/test_file.h"

namespace {

using hisnet::testing::run_hisnet;

void expect_failure(const std::string& args, const std::string& fragment) {
  const auto r = run_hisnet(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
}

// A file of this test process's own (tests/support/test_file.h).
std::string write_temp(const std::string& name, const std::string& text) {
  return hisnet::testing::write_test_file(name, text);
}

TEST(ImpedanceCommand, JsonHasPortsParametersAndClosedForm) {
  const auto r = run_hisnet("impedance 'C | (R + I)' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["ports"], nlohmann::json::array({"P"}));
  EXPECT_EQ(j["parameters"], nlohmann::json::array({"R", "I", "C"}));
  EXPECT_EQ(j["Z"][0][0]["num"], "I*s + R");
  EXPECT_EQ(j["Z"][0][0]["den"], "C*I*s^2 + C*R*s + 1");
  EXPECT_FALSE(j.contains("value"));
}

TEST(ImpedanceCommand, EvalAddsValuesForEveryEntry) {
  const auto r = run_hisnet("impedance 'R + C' --set R=2,C=0.5 --eval 0+1j --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["value"][0][0][0].get<double>(), 2.0, 1e-12);   // R
  EXPECT_NEAR(j["value"][0][0][1].get<double>(), -2.0, 1e-12);  // 1/(C j)
}

TEST(ImpedanceCommand, NetlistFileGivesMultiPortMatrix) {
  const auto path = write_temp("hisnet_cli_pipe.net",
                               "R_Au A1 nA 2.5e8\nR_Al A2 nA 2.5e8\nR_Aa nA nC 1e8\nC_A nC 0 "
                               "3.7e-10\nport A1 A1\nport A2 A2\n");
  const auto r = run_hisnet("impedance " + path + " --eval 0+9.42j --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["Z"].size(), 2u);
  EXPECT_NEAR(j["value"][0][1][0].get<double>(), 1e8, 1e-3);  // Z_b real part = R_a
}

TEST(ImpedanceCommand, LatexOutput) {
  const auto r = run_hisnet("impedance 'R_a + C_A' --latex");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\\frac{C_{A} R_{a} s + 1}{C_{A} s}"), std::string::npos) << r.output;
}

TEST(ImpedanceCommandErrors, UnknownElementLetter) {
  expect_failure("impedance 'R + L'", "<expression>:1:5: unknown element kind 'L'");
}
TEST(ImpedanceCommandErrors, ParseErrorInFileHasFileLineColumn) {
  const auto path = write_temp("hisnet_cli_bad.net", "R1 a 0\nR2 a 0 12x\nport P a\n");
  expect_failure("impedance " + path, path + ":2:8: invalid value");
}
TEST(ImpedanceCommandErrors, MissingFile) {
  expect_failure("impedance /nonexistent/net.net", "cannot read netlist file");
}
TEST(ImpedanceCommandErrors, PortWithoutImpedance) {
  const auto path = write_temp("hisnet_cli_open.net", "R1 a b\nR2 a b\nport P a\n");
  expect_failure("impedance " + path, "impedance does not exist");
}
TEST(ImpedanceCommandErrors, UnknownSetParameterListsTheKnownOnes) {
  expect_failure("impedance 'R + C' --set X=1", "no parameter 'X'; its parameters are R, C");
}
TEST(ImpedanceCommandErrors, NegativeValue) {
  expect_failure("impedance 'R + C' --set R=-1", "value -1 is out of range");
}
TEST(ImpedanceCommandErrors, NonFiniteValue) {
  expect_failure("impedance 'R + C' --set R=inf", "must be finite");
}
TEST(ImpedanceCommandErrors, MissingValueForEval) {
  expect_failure("impedance 'R + C' --set R=1 --eval 1j", "'C' has no value");
}
TEST(ImpedanceCommandErrors, BadComplexNumber) {
  expect_failure("impedance 'R' --set R=1 --eval 1+2k", "not a complex number");
}
TEST(ImpedanceCommandErrors, EvalAtAPole) {
  expect_failure("impedance 'C' --set C=1 --eval 0", "is a pole");
}

}  // namespace
