// `hisnet design --vehicle-model full-car` (docs/MODEL.md §5.8): the report names the full
// car, its references and every design's pitch and warp; a rerun resumes; the half car's flags
// and stages that have no full-car form are refused by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::testing::run_hisnet;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("hisnet-full-car-design-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

void expect_failure(const std::string& args, const std::string& fragment) {
  const auto r = run_hisnet(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
}

TEST(FullCarDesign, TheReportNamesTheFullCarItsReferencesAndEveryDesignsPitchAndWarp) {
  const fs::path out = fresh_dir("report");
  const std::string args =
      "design --vehicle-model full-car --network 'R | C' --budget 80 "
      "--threads 1 --seed 2 --out " +
      out.string();
  const auto r = run_hisnet(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Full car (7-DOF"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pitch (deg)"), std::string::npos) << r.output;
  std::ifstream in(out / "report.json");
  const json j = json::parse(in);
  const json& s = j["settings"];
  EXPECT_EQ(s["vehicle_model"], "full-car");
  EXPECT_EQ(s["full_car"]["layout"], "cross-axle");
  EXPECT_EQ(s["full_car"]["bump_corner"], "FR");
  EXPECT_GT(s["pitch_ref_deg"].get<double>(), 0.0);
  EXPECT_EQ(s["warp_limit_N_per_m"], s["warp_ref_N_per_m"]);  // --warp-limit 1
  for (const json* d : {&j["benchmark"], &j["optimised_benchmark"], &j["candidates"][0]}) {
    ASSERT_TRUE(d->contains("full_car")) << d->dump();
    const json& f = (*d)["full_car"];
    if (!(*d)["feasible"].get<bool>()) continue;
    EXPECT_LE(f["peak_pitch_deg"].get<double>(), s["pitch_ref_deg"].get<double>());
    EXPECT_LE(f["warp_stiffness_N_per_m"].get<double>(), s["warp_limit_N_per_m"].get<double>());
  }
  // The full car's time histories (bump at the corner, fishhook, braking): each design's
  // sampled peaks approach the evaluator's continuous-time extremes from below.
  const auto column_peak = [&](const std::string& file, const std::string& column) {
    std::ifstream csv(out / file);
    std::string line;
    std::getline(csv, line);
    std::size_t index = 0, at = 0;
    for (std::size_t k = 0, start = 0;; ++k) {
      const std::size_t end = line.find(',', start);
      if (line.substr(start, end - start) == column) index = k, at = 1;
      if (end == std::string::npos) break;
      start = end + 1;
    }
    EXPECT_EQ(at, 1u) << column << " not in " << file;
    double peak = 0.0;
    while (std::getline(csv, line)) {
      std::size_t start = 0;
      for (std::size_t k = 0; k < index; ++k) start = line.find(',', start) + 1;
      peak = std::max(peak, std::abs(std::stod(line.substr(start))));
    }
    return peak;
  };
  const double J = j["benchmark"]["J"].get<double>();
  const double force = column_peak("bump.csv", "F_FR_benchmark");
  EXPECT_LE(force, J * (1 + 1e-9));
  EXPECT_GE(force, 0.97 * J);
  const double pitch = column_peak("braking.csv", "phi_benchmark") * 180.0 / M_PI;
  EXPECT_LE(pitch, s["pitch_ref_deg"].get<double>() * (1 + 1e-9));
  EXPECT_GE(pitch, 0.99 * s["pitch_ref_deg"].get<double>());
  EXPECT_GT(column_peak("fishhook.csv", "theta_best"), 0.0);
  for (const char* f : {"bump_F_FR.gp", "fishhook_theta.gp", "braking_phi.gp", "bump_F_tFR.gp",
                        "bump_Delta_FR.gp"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream md_in(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("![braking_phi](braking_phi.png)"), std::string::npos) << md;

  // The same command again reuses both stored results; the half car's study of the same
  // network is another configuration and reuses none.
  const auto again = run_hisnet(args + " --json");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(json::parse(again.output)["reused"], 2);
  const auto half = run_hisnet(
      "design --network 'R | C' --budget 80 --threads 1 --seed 2 "
      "--no-plots --json --out " +
      out.string());
  ASSERT_EQ(half.exit_code, 0) << half.output;
  EXPECT_EQ(json::parse(half.output)["reused"], 0);
  EXPECT_EQ(json::parse(half.output)["settings"]["vehicle_model"], "half-car");
  fs::remove_all(out);
}

TEST(FullCarDesign, TheLayoutTheCornerAndTheWarpLimitReachTheStudy) {
  const fs::path out = fresh_dir("per-axle");
  const auto r = run_hisnet(
      "design --vehicle-model full-car --layout per-axle --bump-corner RL --warp-limit 1.5 "
      "--network 'R | C' --budget 40 --threads 1 --json --out " +
      out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json j = json::parse(r.output);
  const json& s = j["settings"];
  EXPECT_EQ(s["full_car"]["layout"], "per-axle");
  EXPECT_EQ(s["full_car"]["bump_corner"], "RL");
  EXPECT_EQ(s["load_cases"]["cost"], "peak |F_RL| over the bump");
  EXPECT_FALSE(s["load_cases"]["bump"].contains("wheel"));
  EXPECT_DOUBLE_EQ(s["warp_limit_N_per_m"].get<double>(),
                   1.5 * s["warp_ref_N_per_m"].get<double>());
  // The per-axle car is stiffer in warp than the cross-axle one (docs/MODEL.md §3.8).
  EXPECT_GT(s["warp_ref_N_per_m"].get<double>(), 40e3);
  fs::remove_all(out);
}

TEST(FullCarDesign, FlagsAndStagesWithoutAFullCarFormAreRefusedByName) {
  const std::string out = " --out " + fresh_dir("refused").string();
  expect_failure("design --layout per-axle" + out, "--layout applies to --vehicle-model full-car");
  expect_failure("design --bump-corner RL" + out, "--bump-corner applies to");
  expect_failure("design --vehicle-model full-car --bump-wheel left" + out, "--bump-corner");
  expect_failure("design --vehicle-model full-car --physical" + out, "--physical");
  expect_failure("design --vehicle-model full-car --warp-limit 0.5" + out, "--warp-limit");
  expect_failure("design --vehicle-model full-car --braking-deceleration 3" + out,
                 "--braking-deceleration");
  expect_failure("design --vehicle-model full-car --port-model" + out, "--port-model");
  expect_failure("design --vehicle-model three-wheeler" + out, "--vehicle-model");
  // An asymmetric vehicle has no full car (its front axle must be left-right alike): refused
  // before the output folder is touched.
  expect_failure("design --vehicle-model full-car --set k_L=30000" + out, "k_L");
}

// A full-car host (docs/MODEL.md §3.9): the candidates at its --replace sites, the benchmark the
// host as written; the half car's and the full car's hosts are each refused on the other car.
TEST(FullCarDesign, AFullCarHostIsDesignedAtItsReplaceSites) {
  const fs::path out = fresh_dir("host");
  const std::string host = HISNET_SOURCE_DIR "/specs/hosts/his_cross_axle.net";
  const auto r = run_hisnet("design --vehicle-model full-car --host " + host +
                            " --replace R_Aa --network 'R | C' --budget 40 --threads 1 --json "
                            "--no-plots --out " +
                            out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json j = json::parse(r.output);
  EXPECT_EQ(j["settings"]["host"], host);
  EXPECT_EQ(j["settings"]["replace"], json::array({"R_Aa"}));
  ASSERT_EQ(j["candidates"].size(), 1u);
  EXPECT_NE(j["candidates"][0]["network"].get<std::string>().find("at R_Aa,R_Ba of"),
            std::string::npos)
      << j["candidates"][0].dump();  // mirrored into pipeline B
  EXPECT_TRUE(j["candidates"][0].contains("full_car"));
  EXPECT_TRUE(fs::exists(out / "braking.csv"));  // the host's traces, plots not drawn
  // The host's benchmark is its own car: its oil legs make J higher than the built-in layout's
  // benchmark (2022 N, docs/MODEL.md §5.8) by more than the search's tolerance.
  const double J_host = j["benchmark"]["J"].get<double>();
  const auto built_in = run_hisnet(
      "design --vehicle-model full-car --network 'R | C' --budget 40 --threads 1 --json "
      "--no-plots --out " +
      (out / "built-in").string());
  ASSERT_EQ(built_in.exit_code, 0) << built_in.output;
  EXPECT_GT(J_host, 1.05 * json::parse(built_in.output)["benchmark"]["J"].get<double>());
  fs::remove_all(out);

  const std::string o = " --out " + fresh_dir("host-refused").string();
  expect_failure("design --vehicle-model full-car --host " HISNET_SOURCE_DIR
                 "/specs/hosts/his_single_axle.net --replace R_Aa" +
                     o,
                 "a half-car host");
  expect_failure("design --host " + host + " --replace R_Aa" + o, "a full-car host");
  expect_failure("design --vehicle-model full-car --host " + host +
                     " --replace R_Aa --layout "
                     "per-axle" +
                     o,
                 "--layout with --host");
  expect_failure("design --vehicle-model full-car --replace R_Aa" + o, "need a full-car host");
}

// --objective (docs/MODEL.md §5.8): J is the named output at the bump's corner, or its RMS on
// the four-wheel road; the road's J of the benchmark is `full-car --scenario road`'s figure.
TEST(FullCarDesign, TheObjectiveIsChosenOnTheCommandLine) {
  const fs::path out = fresh_dir("objective");
  const auto r = run_hisnet(
      "design --vehicle-model full-car --objective road:zdd_s --road-speed 25 --network 'R | C' "
      "--budget 40 --threads 1 --json --no-plots --out " +
      out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json j = json::parse(r.output);
  EXPECT_EQ(j["settings"]["load_cases"]["cost"],
            "RMS zdd_s over the ISO 8608 class C road at 25 m/s");
  const auto road =
      run_hisnet("full-car --scenario road --layout cross-axle --road-speed 25 --json");
  ASSERT_EQ(road.exit_code, 0) << road.output;
  const double expected = json::parse(road.output)["layouts"][0]["rms"]["zdd_s"].get<double>();
  EXPECT_NEAR(j["benchmark"]["J"].get<double>(), expected, 1e-9 * expected);
  EXPECT_TRUE(j["candidates"][0].contains("full_car"));  // the same three constraints

  const auto tyre = run_hisnet(
      "design --vehicle-model full-car --objective F_tR --bump-corner RL --network 'R | C' "
      "--budget 40 --threads 1 --json --no-plots --out " +
      (out / "tyre").string());
  ASSERT_EQ(tyre.exit_code, 0) << tyre.output;
  EXPECT_EQ(json::parse(tyre.output)["settings"]["load_cases"]["cost"],
            "peak |F_tRL| over the bump");
  fs::remove_all(out);

  const std::string o = " --out " + fresh_dir("objective-refused").string();
  expect_failure("design --vehicle-model full-car --objective F_L" + o, "not a full-car objective");
  expect_failure("design --objective road:theta" + o, "'theta' is not an objective output");
  expect_failure("design --objective F_tR --road-class D" + o,
                 "--road-class applies only to a road objective");
  expect_failure("design --objective road:zdd_s --cost peak" + o, "a random road has no peak");
  expect_failure("design --objective F_tR --physical" + o, "--physical with --objective");
}

}  // namespace
