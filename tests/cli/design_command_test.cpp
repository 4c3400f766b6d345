// `hisnet design`: reports, resume, feasibility and option errors (tiny budgets: fast).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "study/design_record.h"
#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::testing::run_hisnet;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hisnet-design-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

int count_lines(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  for (std::string l; std::getline(in, l);) n += !l.empty();
  return n;
}

void expect_failure(const std::string& args, const std::string& fragment) {
  const auto r = run_hisnet(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
}

const char* kSmall = " --only N4,N7,N17 --budget 40 --threads 2 --seed 3 --no-plots";

TEST(DesignCommand, WritesReportJsonWithTheRequiredKeysAndResumesFromRunsJsonl) {
  const fs::path dir = fresh_dir("resume");
  const std::string args = std::string("design") + kSmall + " --out " + dir.string();
  const auto first = run_hisnet(args);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  // Not a terminal: plain progress lines (a batch job's log), the last one at the end.
  EXPECT_NE(first.output.find("progress: 4/4 done"), std::string::npos) << first.output;
  const json a = read_json(dir / "report.json");
  for (const char* key : {"benchmark", "optimised_benchmark", "candidates", "best"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  for (const char* key : {"J", "peak_roll_deg"}) {
    EXPECT_TRUE(a["benchmark"][key].is_number()) << key;
    EXPECT_TRUE(a["optimised_benchmark"][key].is_number()) << key;
  }
  EXPECT_EQ(a["record_format"], hisnet::study::kDesignRecordFormat);
  EXPECT_EQ(hisnet::study::DesignRecord::from_json(a["benchmark"]).role, "benchmark");
  EXPECT_EQ(hisnet::study::DesignRecord::from_json(a["optimised_benchmark"]).role,
            "optimised_benchmark");
  ASSERT_EQ(a["candidates"].size(), 3u);
  for (const auto& c : a["candidates"]) {
    // The design record's core (study/design_record.h), read by the one reader.
    const auto core = hisnet::study::DesignRecord::from_json(c);
    EXPECT_EQ(core.role, "candidate");
    EXPECT_FALSE(core.network.empty());
    EXPECT_EQ(core.units.at("C_A"), "m^3/Pa") << c.dump();
    EXPECT_TRUE(c["values"].contains("C_A")) << c.dump();
    EXPECT_LE(c["evaluations"].get<int>(), 40);
    // What the search knows about its own answer.
    for (const char* key : {"certified", "spread_pct", "starts", "start_set_J", "limits",
                            "reduces_to", "at_limit", "evaluations"}) {
      EXPECT_TRUE(c.contains(key)) << key << " in " << c.dump();
    }
    EXPECT_TRUE(c["certified"].is_boolean());
    EXPECT_EQ(c["start_set_J"].size(), c["starts"].get<std::size_t>());
  }
  // N17 = C | (R + I) contains N4 = R + I (C -> 0) and N7 = R | C (I -> 0), both in the study.
  for (const auto& c : a["candidates"]) {
    if (c["id"] != "N17") continue;
    const auto limits = c["limits"].get<std::vector<std::string>>();
    EXPECT_NE(std::find(limits.begin(), limits.end(), "N4"), limits.end()) << c.dump();
    EXPECT_NE(std::find(limits.begin(), limits.end(), "N7"), limits.end()) << c.dump();
  }
  EXPECT_EQ(count_lines(dir / "runs.jsonl"), 4);  // optimised benchmark + 3 candidates
  EXPECT_EQ(a["reused"], 0);

  // A second run (as after an interruption) reuses every stored line and reports the same.
  const auto second = run_hisnet(args);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  const json b = read_json(dir / "report.json");
  EXPECT_EQ(b["reused"], 4);
  EXPECT_EQ(count_lines(dir / "runs.jsonl"), 4);
  EXPECT_EQ(b["best"], a["best"]);
  for (std::size_t i = 0; i < a["candidates"].size(); ++i) {
    EXPECT_EQ(b["candidates"][i]["id"], a["candidates"][i]["id"]);
    EXPECT_EQ(b["candidates"][i]["J"], a["candidates"][i]["J"]);
    EXPECT_EQ(b["candidates"][i]["values"], a["candidates"][i]["values"]);
  }
  // A different seed is a different configuration: recomputed, appended.
  const auto third = run_hisnet(std::string("design --only N4 --budget 40 --seed 4 --no-plots "
                                            "--out ") +
                                dir.string());
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_EQ(read_json(dir / "report.json")["reused"], 0);
  fs::remove_all(dir);
}

TEST(DesignCommand, OptimisedBenchmarkIsNoWorseAndTheBestHonoursTheRollConstraint) {
  const fs::path dir = fresh_dir("feasible");
  const auto r = run_hisnet(std::string("design") + kSmall + " --json --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json j = json::parse(r.output);
  const double theta_ref = j["settings"]["theta_ref_deg"];
  EXPECT_DOUBLE_EQ(j["benchmark"]["peak_roll_deg"].get<double>(), theta_ref);
  EXPECT_LE(j["optimised_benchmark"]["J"].get<double>(), j["benchmark"]["J"].get<double>());
  EXPECT_LE(j["optimised_benchmark"]["peak_roll_deg"].get<double>(), theta_ref);
  ASSERT_TRUE(j["best"].is_string());
  double best_J = 0;
  for (const auto& c : j["candidates"]) {
    if (c["id"] == j["best"]) {
      EXPECT_TRUE(c["feasible"].get<bool>());
      EXPECT_LE(c["peak_roll_deg"].get<double>(), theta_ref);
      EXPECT_EQ(c["rank"], 1);
      best_J = c["J"];
    }
  }
  for (const auto& c : j["candidates"]) {
    if (c["feasible"].get<bool>()) {
      EXPECT_LE(best_J, c["J"].get<double>()) << c.dump();
    }
  }
  fs::remove_all(dir);
}

TEST(DesignCommand, BenchmarkJMatchesTheSimulatedPeakRightStrutForce) {
  const fs::path dir = fresh_dir("bench");
  const auto d = run_hisnet("design --only N1 --budget 20 --no-plots --json --out " + dir.string());
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const auto s = run_hisnet("simulate --network R --scenario bump --json");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const double J = json::parse(d.output)["benchmark"]["J"];
  const double peak = json::parse(s.output)["outputs"]["F_R"]["peak"];
  EXPECT_NEAR(J, peak, 1e-9 * peak);
  fs::remove_all(dir);
}

TEST(DesignCommand, WritesCsvGnuplotScriptsAndPlotsOfTheBestAgainstBothBenchmarks) {
  const fs::path dir = fresh_dir("plots");
  const auto r = run_hisnet("design --only N17 --budget 30 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"bump.csv", "fishhook.csv", "bump_F_R.gp", "fishhook_theta.gp",
                        "bump_Delta_R.gp", "bump_F_tR.gp", "report.md"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  std::ifstream csv(dir / "bump.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* col :
       {"F_R_benchmark", "F_R_optimised_benchmark", "F_R_best", "F_tR_best", "Delta_R_best"}) {
    EXPECT_NE(header.find(col), std::string::npos) << col << " in " << header;
  }
  if (r.output.find("gnuplot was not found") == std::string::npos) {
    for (const char* f : {"bump_F_R.png", "bump_F_R.svg", "fishhook_theta.png"}) {
      ASSERT_TRUE(fs::exists(dir / f)) << f << "\n" << r.output;
      EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
    }
  }
  fs::remove_all(dir);
}

TEST(DesignCommand, ZeroBudgetIsRejectedNamingTheOption) {
  const fs::path dir = fresh_dir("budget");
  expect_failure("design --budget 0 --out " + dir.string(),
                 "--budget: 0 evaluations per candidate is out of range [10, 1e8]");
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));
}

TEST(DesignCommand, SearchOptionsOutOfRangeAreRejectedNamingTheOption) {
  const fs::path dir = fresh_dir("search");
  expect_failure("design --tolerance 0 --out " + dir.string(), "--tolerance");
  expect_failure("design --tolerance nan --out " + dir.string(), "--tolerance");
  expect_failure("design --tolerance 0.5 --out " + dir.string(), "(0, 0.1]");
  expect_failure("design --start-sets 0 --out " + dir.string(), "--start-sets");
  expect_failure("design --max-sets 2 --out " + dir.string(), "--max-sets");
  expect_failure("design --set-evaluations 5 --out " + dir.string(), "--set-evaluations");
  expect_failure("design --gradient-polish -1 --out " + dir.string(), "--gradient-polish");
  expect_failure("design --local newton --out " + dir.string(), "--local");
  expect_failure("design --budget 100 --set-evaluations 200 --out " + dir.string(),
                 "--set-evaluations");
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));
  fs::remove_all(dir);
}

TEST(DesignCommand, UnknownOrNonFiniteValuesAreRejected) {
  const fs::path dir = fresh_dir("values");
  expect_failure("design --set X_foo=1 --out " + dir.string(), "X_foo");
  expect_failure("design --set m_s=nan --out " + dir.string(), "m_s");
  expect_failure("design --bump-height nan --out " + dir.string(), "--bump-height");
  expect_failure("design --bump-height 0.7 --out " + dir.string(), "(0, 0.5]");
  expect_failure("design --bound I=1e6:1e3 --out " + dir.string(), "bounds of I");
  expect_failure("design --bound Q=1:2 --out " + dir.string(), "Q");
  expect_failure("design --only N99 --out " + dir.string(), "N99");
  expect_failure("design --cost median --out " + dir.string(), "--cost");
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));
  fs::remove_all(dir);
}

TEST(DesignCommand, UnwritableOutputFolderIsAnErrorBeforeAnyWork) {
  const fs::path file = fresh_dir("notadir");
  std::ofstream(file) << "x";
  expect_failure("design --out " + (file / "sub").string(), "--out");
  expect_failure("design --out " + file.string(), "not a directory");
  fs::remove(file);
}

// --objective (cli/ride_objective.h): the half car's J at another output or on the road, named
// in the report with its unit.
TEST(DesignCommand, TheObjectiveNamesWhatJMeasuresInTheReport) {
  const fs::path dir = fresh_dir("objective");
  const auto r = run_hisnet(
      "design --objective road:zdd_s --network 'R | C' --budget 40 --threads 1 --no-plots "
      "--out " +
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json j = read_json(dir / "report.json");
  EXPECT_EQ(j["settings"]["load_cases"]["cost"],
            "RMS zdd_s over the ISO 8608 class C road at 20 m/s");
  const double J = j["benchmark"]["J"].get<double>();
  EXPECT_GT(J, 0.1);  // m/s^2, not a force
  EXPECT_LT(J, 10.0);
  EXPECT_NE(r.output.find("J (m/s^2)"), std::string::npos) << r.output;
  std::ifstream md(dir / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Cost J = RMS zdd_s over the ISO 8608 class C road at 20 m/s;"),
            std::string::npos)
      << text;
  fs::remove_all(dir);
}

// Any placement of a valid host is accepted (issue 13; tests/cli/host_placement_cli_test.cpp
// runs one); a site the host lacks, or lacks the mirror of, is refused naming it.
TEST(DesignCommand, PlacementsAreCheckedAgainstTheHost) {
  const std::string host = std::string(HISNET_SOURCE_DIR) + "/specs/hosts/his_single_axle.net";
  expect_failure("design --host " + host + " --replace R_Zz", "R_Zz");
  const fs::path other = fresh_dir("host.net");
  std::ofstream(other) << "R_Aa a1 0 1e8\nport A1 a1\n";
  expect_failure("design --host " + other.string() + " --replace R_Aa,R_Ba", "R_Ba");
  const fs::path dir = fresh_dir("host");
  const auto r = run_hisnet("design --host " + host +
                            " --replace R_Aa,R_Ba --only N2 --budget 20 "
                            "--no-plots --out " +
                            dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  fs::remove(other);
  fs::remove_all(dir);
}

}  // namespace

namespace {

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

}  // namespace

TEST(DesignCommand, GivenNetworksAreTheCandidatesAndANetlistResumesByStructure) {
  const fs::path dir = fresh_dir("networks");
  fs::create_directories(dir);
  const fs::path net = dir / "bridge.net";
  const std::string bridge =
      "R1 a b 1e8\nR2 a c 2e8\nC5 b c 1e-10\nR3 b 0 2e8\nI4 c 0 1e6\nport P a\n";
  write_file(net, bridge);
  const std::string args = "design --network " + net.string() +
                           " --network 'R | (I + C)' --budget 30 --threads 2 --seed 3 "
                           "--no-plots --out " +
                           (dir / "out").string();
  const auto first = run_hisnet(args);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const json a = read_json(dir / "out" / "report.json");
  ASSERT_EQ(a["candidates"].size(), 2u);
  std::vector<std::string> ids;
  for (const auto& c : a["candidates"]) ids.push_back(c["id"].get<std::string>());
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<std::string>{"N15", "bridge"}));  // R | (I + C) is checked in
  for (const auto& c : a["candidates"]) {
    if (c["id"] != "bridge") continue;
    for (const char* p : {"R1", "R2", "R3", "I4", "C5", "C_A"}) {
      EXPECT_TRUE(c["values"].contains(p)) << p << " in " << c.dump();
    }
  }
  // A value edited in the file changes no evaluator (the values are optimised): all reused.
  write_file(net,
             bridge.substr(0, bridge.find("1e8")) + "3e8" + bridge.substr(bridge.find("1e8") + 3));
  const auto second = run_hisnet(args);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(read_json(dir / "out" / "report.json")["reused"], 3);
  // A different structure under the same file name is a different candidate: recomputed.
  write_file(net, "R1 a b 1e8\nR2 a c 2e8\nC5 b 0 1e-10\nR3 b 0 2e8\nI4 c 0 1e6\nport P a\n");
  const auto third = run_hisnet(args);
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_EQ(read_json(dir / "out" / "report.json")["reused"], 2);
  fs::remove_all(dir);
}

TEST(DesignCommand, GivenNetworksRejectEnumerationOptionsAndDuplicateIds) {
  const fs::path dir = fresh_dir("networks-errors");
  expect_failure("design --network N17 --only N3 --out " + dir.string(),
                 "--network names the candidates itself");
  expect_failure("design --network N17 --elements R=1,C=1 --out " + dir.string(),
                 "--network names the candidates itself");
  expect_failure("design --network N17 --network 'C | (R + I)' --out " + dir.string(),
                 "the id 'N17' is given twice");
  expect_failure("design --network R --out " + dir.string(),
                 "the benchmark is always in the study");
  fs::remove_all(dir);
}

TEST(DesignCommand, PhysicalStageOptionsAreRejectedBeforeTheStudyNamingTheOption) {
  const fs::path dir = fresh_dir("physical-options");
  // The physical stage's range, checked before the network stage runs (no runs.jsonl).
  expect_failure("design --only N4 --physical --physical-budget 5 --out " + dir.string(),
                 "--physical-budget: 5 is out of range [10, ");
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));
  // The physical stage realises series-parallel networks; a netlist is refused at once.
  fs::create_directories(dir);
  const fs::path net = dir / "bridge.net";
  write_file(net, "R1 a b 1e8\nR2 a c 2e8\nC5 b c 1e-10\nR3 b 0 2e8\nI4 c 0 1e6\nport P a\n");
  expect_failure("design --network " + net.string() + " --physical --out " + dir.string(),
                 "--network " + net.string() + " is a netlist");
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));
  fs::remove_all(dir);
}

TEST(DesignCommand, BadInputExitsWithStatusTwoAndNamesTheStepOption) {
  const auto r = run_hisnet("design --step 0.5 --out " + fresh_dir("step").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("hisnet: error: --step: 0.5 is out of range [8e-6, 0.1] (s)"),
            std::string::npos)
      << r.output;
}
