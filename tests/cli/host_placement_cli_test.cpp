// --host/--replace on tf, ss, simulate and design (issue 13, cli/host_placement.h): the shipped
// host's accumulator inlet through the general path gives the branch path's answers; other
// placements run; wrong combinations are refused naming the option.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace {

using hisnet::testing::run_hisnet;

const std::string kHost = std::string(HISNET_SOURCE_DIR) + "/specs/hosts/his_single_axle.net";

std::complex<double> value(const std::string& args) {
  const auto r = run_hisnet(args + " --json");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
  if (r.exit_code != 0) return {NAN, NAN};
  const auto j = nlohmann::json::parse(r.output);
  return {j["value"][0].get<double>(), j["value"][1].get<double>()};
}

void expect_failure(const std::string& args, const std::string& fragment) {
  const auto r = run_hisnet(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
}

TEST(HostPlacementCli, ThePortModelAtTheAccumulatorInletGivesTheBranchPathsValue) {
  const std::string common = "tf --network N17 --set R=1e8,I=1e6,C=1e-10 --eval 0+9.42j";
  const auto branch = value(common);
  const auto port = value(common + " --host " + kHost + " --replace R_Aa --port-model");
  EXPECT_LT(std::abs(port - branch), 1e-9 * std::abs(branch)) << port << " vs " << branch;
}

TEST(HostPlacementCli, TfSsAndSimulateRunACandidateAtTheCylinderValves) {
  const std::string where = " --host " + kHost + " --replace R_Au,R_Al --network 'C | (R + I)'" +
                            " --set R=1e8,I=1e6,C=1e-10";
  const auto v = value("tf --eval 0+9.42j" + where);
  EXPECT_TRUE(std::isfinite(std::abs(v)) && std::abs(v) > 0.0);
  const auto ss = run_hisnet("ss --json" + where);
  ASSERT_EQ(ss.exit_code, 0) << ss.output;
  EXPECT_NE(ss.output.find("eta_A1"), std::string::npos);
  const auto sim = run_hisnet("simulate --scenario bump --json" + where);
  EXPECT_EQ(sim.exit_code, 0) << sim.output;
}

TEST(HostPlacementCli, TheClosedFormIsRefusedForAPortModelWithWhatToAskInstead) {
  expect_failure("tf --network I --set I=1e6 --host " + kHost + " --replace R_Au",
                 "--eval s or --bode");
}

TEST(HostPlacementCli, PlacementOptionsWithoutAHostAreRefused) {
  expect_failure("tf --replace R_Au --eval 1j", "--replace needs --host");
  expect_failure("ss --port-model", "--port-model needs --host");
  expect_failure("ss --host " + kHost + " --no-mirror", "--no-mirror needs --replace");
  expect_failure("ss --host " + kHost + " --replace R_Xy --network R --set R=1e8", "R_Xy");
  expect_failure("design --host " + kHost, "needs --replace");
}

TEST(HostPlacementCli, AHostWithAMissingChamberIsRefusedNamingIt) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("hisnet-host-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "three.net";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs("R1 a 0 1e8\nR2 b 0 1e8\nR3 c 0 1e8\nport A1 a\nport A2 b\nport B1 c\n", f);
    std::fclose(f);
  }
  expect_failure("ss --host " + file.string(), "right_upper");
  std::filesystem::remove_all(dir);
}

// The design through the general path at the accumulator inlet finds the branch path's optimum:
// both certified, the same J within the certificate's tolerance (0.05 %). Not bit-identical:
// a candidate's seed derives from its model's structural signature, which for a port model
// names the host and the sites, and the port path's evaluations agree with the branch path's
// to 1e-9, not bit for bit (PortPath.AtTheAccumulatorInletItGivesTheBranchPathsCost).
TEST(HostPlacementCli, DesignAtTheAccumulatorInletThroughThePortPathFindsTheBranchPathsOptimum) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hisnet-host-design-same-" + std::to_string(::getpid()));
  const auto design = [&](const std::string& how, const std::string& sub) {
    const auto r = run_hisnet("design --network N17 --seed 3 --threads 1 --no-plots --json " + how +
                              " --out " + (dir / sub).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_TRUE(j["candidates"][0]["certified"].get<bool>()) << sub;
    return std::pair{j["candidates"][0]["J"].get<double>(),
                     j["optimised_benchmark"]["J"].get<double>()};
  };
  const auto [branch, branch_ob] = design("--local cobyla", "branch");
  const auto [port, port_ob] = design("--host " + kHost + " --replace R_Aa --port-model", "port");
  EXPECT_NEAR(port, branch, 5e-4 * branch);
  EXPECT_NEAR(port_ob, branch_ob, 1e-6 * branch_ob);  // the benchmark's path is shared
  std::filesystem::remove_all(dir);
}

TEST(HostPlacementCli, DesignRunsCandidatesAtTheCylinderValves) {
  const auto out =
      std::filesystem::temp_directory_path() / ("hisnet-host-design-" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const auto r = run_hisnet("design --host " + kHost +
                            " --replace R_Au,R_Al --network I --network R --budget 60 "
                            "--start-sets 1 --threads 1 --no-plots --json --out " +
                            out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_TRUE(j.contains("candidates"));
  EXPECT_EQ(j["candidates"].size(), 2u);
  // An element at a valve sees one chamber's area, not the roll mode's: no mechanical
  // equivalent is claimed for it; C_A keeps its own.
  for (const auto& c : j["candidates"]) {
    EXPECT_EQ(c["mechanical"].size(), 1u) << c.dump();
    EXPECT_TRUE(c["mechanical"].contains("C_A")) << c.dump();
  }
  std::filesystem::remove_all(out);
}

TEST(HostPlacementCli, DesignGivesEachSiteItsOwnValuesWhenAsked) {
  for (const std::string flag : {"--values-per-site", "--no-mirror"}) {
    SCOPED_TRACE(flag);
    const auto out = std::filesystem::temp_directory_path() /
                     ("hisnet-host-design-sites-" + std::to_string(::getpid()));
    std::filesystem::remove_all(out);
    const auto r = run_hisnet("design --host " + kHost + " --replace R_Au,R_Al " + flag +
                              " --network R --budget 40 --start-sets 1 --threads 1 --no-plots "
                              "--json --out " +
                              out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    ASSERT_EQ(j["candidates"].size(), 1u);
    const auto& parameters = j["candidates"][0]["parameters"];
    EXPECT_NE(std::find(parameters.begin(), parameters.end(), "R@R_Au"), parameters.end())
        << parameters.dump();
    EXPECT_NE(std::find(parameters.begin(), parameters.end(), "R@R_Al"), parameters.end())
        << parameters.dump();
    EXPECT_EQ(j["candidates"][0]["units"]["R@R_Au"], "Pa s/m^3");
    std::filesystem::remove_all(out);
  }
}

}  // namespace

namespace {

// A host of the user's own is the study's benchmark, not the shipped one: its J is the host's
// own response (simulate of the host as written, an independent path), and the optimised
// benchmark frees the accumulator-inlet R and C_A as the shipped benchmark frees R_a and C_A.
TEST(HostPlacementCli, AHostOfYourOwnIsTheStudysBenchmark) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("hisnet-own-host-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto host = dir / "legs.net";
  const auto write_host = [&](const std::string& inertance) {
    std::string text;
    std::ifstream in(kHost);
    for (std::string line; std::getline(in, line);) {
      // Each valve in series with a pipe leg's inertance (25 mm x 1 m: 1.772e6 kg/m^4).
      if (line.rfind("R_Au a1 nA", 0) == 0) line = "R_Au a1 x1 R_u\nI_Au x1 nA " + inertance;
      if (line.rfind("R_Al a2 nA", 0) == 0) line = "R_Al a2 x2 R_l\nI_Al x2 nA " + inertance;
      if (line.rfind("R_Bl b1 nB", 0) == 0) line = "R_Bl b1 x3 R_l\nI_Bl x3 nB " + inertance;
      if (line.rfind("R_Bu b2 nB", 0) == 0) line = "R_Bu b2 x4 R_u\nI_Bu x4 nB " + inertance;
      text += line + "\n";
    }
    std::ofstream(host) << text;
  };
  const std::string design = "design --host " + host.string() +
                             " --replace R_Aa,R_Ba --network N17 --budget 300 --start-sets 1 "
                             "--threads 1 --no-plots --json --out " +
                             (dir / "out").string();
  write_host("1.772e6");
  const auto r = run_hisnet(design);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const auto sim = run_hisnet("simulate --host " + host.string() + " --scenario bump --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const double host_J = nlohmann::json::parse(sim.output)["outputs"]["F_R"]["peak"];
  const double shipped_J = nlohmann::json::parse(
      run_hisnet("simulate --scenario bump --json").output)["outputs"]["F_R"]["peak"];
  EXPECT_NEAR(j["benchmark"]["J"].get<double>(), host_J, 1e-6 * host_J);
  EXPECT_GT(std::abs(host_J - shipped_J), 1e-2 * shipped_J);  // the legs do change it
  const auto& ob = j["optimised_benchmark"];
  EXPECT_TRUE(ob["values"].contains("R")) << ob.dump();
  EXPECT_TRUE(ob["values"].contains("C_A")) << ob.dump();
  EXPECT_LE(ob["J"].get<double>(), j["benchmark"]["J"].get<double>() * (1 + 1e-9));
  // The same file with other numbers is another car: nothing stored for the first is reused.
  write_host("5e6");
  const auto again = run_hisnet(design);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto j2 = nlohmann::json::parse(again.output);
  EXPECT_EQ(j2["reused"].get<int>(), 0);
  EXPECT_NE(j2["optimised_benchmark"]["J"].get<double>(), ob["J"].get<double>());
  std::filesystem::remove_all(dir);
}

TEST(HostPlacementCli, AHostValueOutsideItsPhysicalRangeIsRefusedAtItsPosition) {
  // The host's own numbers reach the vehicle model unchanged, so they are checked as a netlist's
  // values are for tf, ss and simulate (docs/MODEL.md 4.1); a replaced element's is not used.
  const auto path = std::filesystem::temp_directory_path() /
                    ("hisnet-bad-host-" + std::to_string(::getpid()) + ".net");
  {
    std::string text;
    std::ifstream in(kHost);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("R_Bu ", 0) == 0) line = "R_Bu b2 nB 1e300";
      if (line.rfind("R_Aa ", 0) == 0) line = "R_Aa nA nA2 1e300";
      text += line + "\n";
    }
    std::ofstream(path) << text;
  }
  const std::string common =
      "tf --network N17 --set R=1e8,I=1e6,C=1e-10 --eval 0+9.42j --host " + path.string();
  expect_failure(common + " --replace R_Aa --no-mirror", path.string() + ":17:12:");
  expect_failure(common + " --replace R_Aa --no-mirror", "R_Bu");
  // Replacing both offending elements leaves nothing to refuse.
  const auto r = run_hisnet(
      "tf --network N17 --eval 0+9.42j --host " + path.string() +
      " --replace R_Aa,R_Bu --no-mirror --set R@R_Aa=1e8,I@R_Aa=1e6,C@R_Aa=1e-10,R@R_Bu=1e8,"
      "I@R_Bu=1e6,C@R_Bu=1e-10");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::filesystem::remove(path);
}

}  // namespace
