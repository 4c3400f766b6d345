// `hisnet enumerate` driven through CLI11 in-process, its output captured and parsed.
#include "cli/enumerate_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "enumeration/catalogue.h"
#include "network/errors.h"

namespace hisnet {
namespace {

std::string run(const std::vector<std::string>& args) {
  CLI::App app{"hisnet"};
  app.require_subcommand(1);
  cli::add_enumerate_command(app);
  std::vector<std::string> argv = {"enumerate"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::reverse(argv.begin(), argv.end());  // CLI11 takes the arguments last-first
  std::ostringstream out;
  std::streambuf* old = std::cout.rdbuf(out.rdbuf());
  try {
    app.parse(argv);
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  return out.str();
}

nlohmann::json run_json(std::vector<std::string> args) {
  args.push_back("--json");
  return nlohmann::json::parse(run(args));
}

TEST(EnumerateCommand, JsonListsTheSeventeenWithFamiliesAndImpedances) {
  const auto j = run_json({"--elements", "R=1,I=1,C=1", "--accumulator"});
  EXPECT_EQ(j["elements"], (nlohmann::json{{"R", 1}, {"I", 1}, {"C", 1}}));
  EXPECT_EQ(j["mode"], "up-to");
  EXPECT_EQ(j["count"], 17);
  ASSERT_EQ(j["networks"].size(), 17u);
  const auto& n17 = j["networks"][16];
  EXPECT_EQ(n17["id"], "N17");
  EXPECT_EQ(n17["expr"], "C | (R + I)");
  EXPECT_EQ(n17["Z"]["num"], "I*s + R");
  EXPECT_EQ(n17["Z"]["den"], "C*I*s^2 + C*R*s + 1");
  std::set<std::string> families;
  for (const auto& n : j["networks"]) families.insert(n["family"].get<std::string>());
  EXPECT_EQ(families.size(), 12u);
  EXPECT_EQ(j["networks"][2]["family"], "N1");
  EXPECT_EQ(j["networks"][2]["family_by_limit"], true);
}

TEST(EnumerateCommand, ExactModeKeepsIds) {
  const auto j = run_json({"--elements", "R=1,I=1,C=1", "--exact"});
  EXPECT_EQ(j["count"], 8);
  EXPECT_EQ(j["networks"][0]["id"], "N10");
}

TEST(EnumerateCommand, HostPlacementAddsTheHostImpedanceAndDetectsTheAccumulator) {
  const auto j =
      run_json({"--elements", "R=1,I=1,C=1", "--host",
                HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net", "--replace", "R_Aa,R_Ba"});
  EXPECT_EQ(j["family_context"], "series-compliance");
  const auto& hz = j["networks"][0]["host_Z"];
  EXPECT_EQ(hz["ports"], (nlohmann::json{"A1", "A2", "B1", "B2"}));
  EXPECT_EQ(hz["Z"][0][1]["num"], "C_A*R*s + 1");
  EXPECT_EQ(hz["Z"][0][1]["den"], "C_A*s");
}

TEST(EnumerateCommand, GenericNetworksListSlotsAndLimits) {
  const auto j = run_json({"--elements", "R=1,I=1,C=1", "--generic"});
  ASSERT_EQ(j["generic"].size(), 2u);
  EXPECT_EQ(j["generic"][0]["backbone"], "R + I");
  EXPECT_EQ(j["generic"][0]["slots"][0]["unused"], "inf");
  EXPECT_EQ(j["generic"][1]["slots"][3]["unused"], "0");
}

TEST(EnumerateCommand, BridgesComeWithNetlistsAndImpedances) {
  const auto j = run_json({"--elements", "R=4,C=1", "--exact", "--bridges"});
  EXPECT_EQ(j["bridge_count"], 2);
  EXPECT_EQ(j["bridges"][0]["id"], "B1");
  EXPECT_NE(j["bridges"][0]["netlist"].get<std::string>().find("port P p"), std::string::npos);
}

TEST(EnumerateCommand, ErrorsAreClear) {
  EXPECT_THROW(run({"--elements", "R=3,I=3,C=3"}), OutputLimitError);
  EXPECT_THROW(run({"--elements", "R=1,Q=1"}), ParseError);
  EXPECT_THROW(run({"--elements", "R=1", "--host",
                    HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net", "--replace", "R_X"}),
               ValueError);
  EXPECT_THROW(run({"--elements", "R=1", "--replace", "R_Aa"}), CLI::ParseError);
}

}  // namespace
}  // namespace hisnet
