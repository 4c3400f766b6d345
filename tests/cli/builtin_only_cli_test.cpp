// The hisnet program of a build without the symbolic layer (HISNET_BUILD_SYMBOLIC=OFF): the
// built-in models work; a network that is not built in, and the commands that need GiNaC, fail
// with a message naming the build option.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/run_command.h"

namespace {

using hisnet::testing::run_hisnet;

constexpr const char* kNoSymbolic = "this build has no symbolic layer (HISNET_BUILD_SYMBOLIC=OFF)";

void expect_no_symbolic_layer(const std::string& args, const std::string& what) {
  const auto r = run_hisnet(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(kNoSymbolic), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("-DHISNET_BUILD_SYMBOLIC=ON"), std::string::npos) << r.output;
}

TEST(BuiltinOnlyCli, EvaluatesABuiltInModel) {
  const auto r = run_hisnet(
      "tf --network N17 --set R=1e8,I=1e6,C=1e-10 --output theta --input M_x --eval 0 --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto bench = run_hisnet("tf --network R --eval 0+6.28j --json");
  EXPECT_EQ(bench.exit_code, 0) << bench.output;
}

TEST(BuiltinOnlyCli, SimulatesTheBenchmark) {
  const auto r = run_hisnet("simulate --network R --scenario bump --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(BuiltinOnlyCli, ANetworkThatIsNotBuiltInNamesTheBuildOption) {
  expect_no_symbolic_layer("tf --network 'R1 + R2' --eval 0+6.28j",
                           "network R1 + R2 is not built in");
}

TEST(BuiltinOnlyCli, ADesignOfNewNetworksFailsBeforeTheStudy) {
  const auto out = std::filesystem::path(::testing::TempDir()) / "hisnet-builtin-only-design";
  expect_no_symbolic_layer("design --elements R=2 --out " + out.string(), "is not built in");
}

TEST(BuiltinOnlyCli, CommandsThatNeedGinacSaySo) {
  expect_no_symbolic_layer("impedance 'R + C'", "hisnet impedance");
  expect_no_symbolic_layer("enumerate --elements R=1,C=1", "hisnet enumerate");
  expect_no_symbolic_layer("tf --network N12", "closed form");
}

}  // namespace
