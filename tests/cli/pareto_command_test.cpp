// `hisnet pareto`: the files it writes, its agreement with `hisnet design`, resume, and its
// option errors (tiny budgets: fast).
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

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hisnet-pareto-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

const char* kSmall =
    " --only N7,N17 --budget 300 --threads 2 --seed 3 --no-plots --points 3 --roll-range 0.9:1.1"
    " --point-evaluations 60";

TEST(ParetoCommand, WritesEveryFrontTheEnvelopeAndAgreesWithDesignAtTheBenchmarksRoll) {
  const fs::path dir = fresh_dir("files");
  const auto r = run_hisnet(std::string("pareto") + kSmall + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f :
       {"pareto.json", "report.md", "envelope.csv", "pareto.gp", "pareto_plot.dat", "fronts.jsonl",
        "runs.jsonl", "fronts/N7.csv", "fronts/N17.csv", "fronts/optimised_benchmark.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const json p = read_json(dir / "pareto.json");
  ASSERT_EQ(p["fronts"].size(), 3u);
  ASSERT_EQ(p["envelope"].size(), 3u);
  EXPECT_FALSE(p["pareto_optimal"].empty());

  // The same study through `hisnet design`: its optima are the fronts' points at r = 1.
  const fs::path design_dir = fresh_dir("design");
  const auto d = run_hisnet(
      "design --only N7,N17 --budget 300 --threads 2 --seed 3 --no-plots "
      "--out " +
      design_dir.string());
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const json report = read_json(design_dir / "report.json");
  for (const auto& front : p["fronts"]) {
    const json* design = nullptr;
    if (front["id"] == "optimised_benchmark") design = &report["optimised_benchmark"];
    for (const auto& c : report["candidates"]) {
      if (c["id"] == front["id"]) design = &c;
    }
    ASSERT_NE(design, nullptr) << front["id"];
    bool found = false;
    for (const auto& point : front["points"]) {
      if (point["roll_ratio"].get<double>() != 1.0) continue;
      found = true;
      EXPECT_DOUBLE_EQ(point["J"].get<double>(), (*design)["J"].get<double>()) << front["id"];
    }
    EXPECT_TRUE(found) << front["id"];
  }

  // N17 = C | (R + I) contains N7 = R | C (I -> 0): its front is nowhere worse.
  const json* n7 = nullptr;
  const json* n17 = nullptr;
  for (const auto& front : p["fronts"]) {
    if (front["id"] == "N7") n7 = &front;
    if (front["id"] == "N17") n17 = &front;
  }
  ASSERT_TRUE(n7 && n17);
  for (std::size_t k = 0; k < (*n7)["points"].size(); ++k) {
    const json& a = (*n17)["points"][k];
    const json& b = (*n7)["points"][k];
    if (!b["feasible"].get<bool>()) continue;
    ASSERT_TRUE(a["feasible"].get<bool>()) << k;
    EXPECT_LE(a["J"].get<double>(), b["J"].get<double>()) << k;
  }

  // A second run reuses the stored fronts.
  const auto again = run_hisnet(std::string("pareto") + kSmall + " --out " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_json(dir / "pareto.json")["reused"], 3) << again.output;
  fs::remove_all(dir);
  fs::remove_all(design_dir);
}

TEST(ParetoCommand, TheTyreForceAgainstRollIsAFrontOfItsOwn) {
  const fs::path dir = fresh_dir("tyre");
  const auto r = run_hisnet(std::string("pareto") + kSmall + " --objectives F_tR,peak_roll --out " +
                            dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json p = read_json(dir / "pareto.json");
  EXPECT_EQ(p["objective"], "peak |F_tR|");
  EXPECT_EQ(p["objective_unit"], "N");
  // The study's anchors are those of the tyre-force problem: its runs.jsonl is another study's.
  const json& front = p["fronts"][0];
  ASSERT_TRUE(front["points"][1]["J"].is_number());
  EXPECT_NE(p["benchmark"]["J"].get<double>(), 2194.84);
  fs::remove_all(dir);
}

TEST(ParetoCommand, TheBodysAccelerationOnTheIsoRoadIsAFrontOfItsOwn) {
  const fs::path dir = fresh_dir("road");
  const auto r =
      run_hisnet(std::string("pareto") + kSmall +
                 " --objectives road:zdd_s,peak_roll --road-class D --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json p = read_json(dir / "pareto.json");
  EXPECT_EQ(p["objective"], "RMS zdd_s");
  EXPECT_EQ(p["objective_unit"], "m/s^2");
  EXPECT_EQ(p["load_case"], "the ISO 8608 class D road at 20 m/s");
  // The benchmark's RMS body acceleration on a class D road (class C: about 1.1 m/s^2; D has
  // 4x the PSD, so 2x the RMS).
  const double J = p["benchmark"]["J"].get<double>();
  EXPECT_GT(J, 1.5);
  EXPECT_LT(J, 3.0);
  for (const auto& front : p["fronts"]) {
    for (const auto& point : front["points"]) {
      if (point["feasible"].get<bool>()) {
        EXPECT_LT(point["J"].get<double>(), 1.5 * J);
      }
    }
  }
  EXPECT_NE(r.output.find("over the ISO 8608 class D road at 20 m/s"), std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

TEST(ParetoCommand, BadOptionsNameTheOptionAndTheRange) {
  const fs::path dir = fresh_dir("errors");
  const auto expect_failure = [&](const std::string& args, const std::string& fragment) {
    const auto r = run_hisnet("pareto --only N7 --no-plots --out " + dir.string() + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  };
  expect_failure("--points 2", "--points: 2 is out of range [3, 200]");
  expect_failure("--roll-range 1.1:1.3", "--roll-range");
  expect_failure("--roll-range 0.8", "--roll-range 0.8: malformed");
  expect_failure("--roll-range 0.8:x", "finite decimal");
  expect_failure("--top -1", "--top");
  expect_failure("--point-evaluations 5", "--point-evaluations");
  expect_failure("--objectives F_tR", "the second objective must be peak_roll");
  expect_failure("--objectives theta,peak_roll", "'theta' is not an objective output");
  expect_failure("--objectives road:theta,peak_roll", "'theta' is not an objective output");
  expect_failure("--objectives road:zdd_s,peak_roll --road-class Q",
                 "--road-class Q: 'Q' is not an ISO 8608 class");
  expect_failure("--objectives road:zdd_s,peak_roll --road-speed -3",
                 "--road-speed: -3 is out of range");
  expect_failure("--objectives road:zdd_s,peak_roll --cost peak", "a random road has no peak");
  expect_failure("--objectives road:z_s,peak_roll", "--objectives: 'z_s' on the rough road");
  expect_failure("--road-class D", "--road-class applies only to a road objective");
  expect_failure("--objectives F_tR,peak_roll --road-speed 30",
                 "--road-speed applies only to a road objective");
  fs::remove_all(dir);
}

}  // namespace
