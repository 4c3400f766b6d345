#include "study/config_hash.h"
#include "study/design_study.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/errors.h"

namespace hisnet::study {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;

std::vector<DesignCandidate> models(const std::vector<std::string>& ids) {
  std::vector<DesignCandidate> out;
  for (const auto& id : ids) out.push_back({NetworkModel::find_builtin(id), "", "", {}});
  return out;
}

DesignOptions small(int budget = 150) {
  DesignOptions o;
  o.budget = budget;
  o.threads = 1;
  o.seed = 7;
  return o;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(DesignCore, OptimisedBenchmarkIsNoWorseThanTheBenchmarkAndFeasible) {
  const auto v = VehicleParameters::defaults();
  const DesignReport r =
      run_design(NetworkModel::find_builtin("benchmark"), models({"N4"}), v, small());
  EXPECT_EQ(r.benchmark.status, "evaluated");
  EXPECT_NEAR(r.benchmark.peak_roll_deg, r.theta_ref_deg, 0.0);
  EXPECT_TRUE(r.optimised_benchmark.feasible) << r.optimised_benchmark.message;
  EXPECT_LE(r.optimised_benchmark.J, r.benchmark.J);
  EXPECT_LE(r.optimised_benchmark.peak_roll_deg, r.theta_ref_deg);
  EXPECT_GE(r.optimised_benchmark.improvement_vs_benchmark_pct, 0.0);
  EXPECT_EQ(r.optimised_benchmark.improvement_vs_optimised_benchmark_pct, 0.0);
  EXPECT_LE(r.optimised_benchmark.evaluations, 150);
}

TEST(DesignCore, ReportedBestHonoursTheRollConstraintAndIsTheLowestFeasibleJ) {
  const auto v = VehicleParameters::defaults();
  const DesignReport r =
      run_design(NetworkModel::find_builtin("benchmark"), models({"N2", "N7", "N17"}), v, small());
  ASSERT_TRUE(r.best.has_value());
  const CandidateResult& best = r.candidates[*r.best];
  EXPECT_TRUE(best.feasible);
  EXPECT_LE(best.peak_roll_deg, r.theta_ref_deg);
  EXPECT_GE(best.constraint_margin_deg, 0.0);
  for (const auto& c : r.candidates) {
    if (c.feasible) {
      EXPECT_LE(best.J, c.J) << c.id;
    }
    EXPECT_TRUE(std::isfinite(c.improvement_vs_benchmark_pct)) << c.id;
    EXPECT_NEAR(c.improvement_vs_benchmark_pct, 100.0 * (r.benchmark.J - c.J) / r.benchmark.J,
                1e-9);
  }
  EXPECT_EQ(r.candidates[r.ranking.front()].id, best.id);
}

TEST(DesignCore, ResultsAreIdenticalForOneThreadOrSeveral) {
  const auto v = VehicleParameters::defaults();
  DesignOptions one = small(120), two = small(120);
  two.threads = 2;
  const auto bench = NetworkModel::find_builtin("benchmark");
  const auto cands = models({"N5", "N9", "N12"});
  const DesignReport a = run_design(bench, cands, v, one);
  const DesignReport b = run_design(bench, cands, v, two);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].J, b.candidates[i].J) << a.candidates[i].id;
    EXPECT_EQ(a.candidates[i].values, b.candidates[i].values) << a.candidates[i].id;
    EXPECT_EQ(a.candidates[i].seed, b.candidates[i].seed);
  }
  EXPECT_EQ(a.optimised_benchmark.J, b.optimised_benchmark.J);
}

TEST(DesignCore, ReportIdsOverrideModelIdsAndMustBeUnique) {
  const auto v = VehicleParameters::defaults();
  const auto bench = NetworkModel::find_builtin("benchmark");
  std::vector<DesignCandidate> c = {{NetworkModel::find_builtin("N7"), "N4", "N4", {}}};
  const DesignReport r = run_design(bench, c, v, small(30));
  EXPECT_EQ(r.candidates[0].id, "N4");
  EXPECT_EQ(r.candidates[0].network, "R | C");
  EXPECT_EQ(r.candidates[0].family, "N4");
  c.push_back({NetworkModel::find_builtin("N4"), "", "", {}});
  EXPECT_THROW(run_design(bench, c, v, small(30)), runtime::OptionError);
}

TEST(DesignCore, CandidateSeedsDependOnTheGlobalSeedAndTheNetworkStructureOnly) {
  EXPECT_EQ(candidate_seed(1, "R + I"), candidate_seed(1, "R + I"));
  EXPECT_NE(candidate_seed(1, "R + I"), candidate_seed(2, "R + I"));
  EXPECT_NE(candidate_seed(1, "R + I"), candidate_seed(1, "R | I"));
}

TEST(DesignCore, TheSameNetworkUnderAnotherReportIdGetsTheSameSeedAndOptimum) {
  const auto v = VehicleParameters::defaults();
  const auto bench = NetworkModel::find_builtin("benchmark");
  const std::vector<DesignCandidate> a{{NetworkModel::find_builtin("N4"), "N4", "", {}}};
  const std::vector<DesignCandidate> b{{NetworkModel::find_builtin("N4"), "renamed", "", {}}};
  const DesignReport ra = run_design(bench, a, v, small());
  const DesignReport rb = run_design(bench, b, v, small());
  EXPECT_EQ(ra.candidates[0].seed, rb.candidates[0].seed);
  EXPECT_EQ(ra.candidates[0].J, rb.candidates[0].J);
  EXPECT_NE(ra.candidates[0].config_hash, rb.candidates[0].config_hash);  // the id is reported
}

TEST(DesignCore, ResultStoreLetsASecondRunReuseEveryResult) {
  const auto dir = fresh_dir("hisnet-design-core-resume");
  const auto v = VehicleParameters::defaults();
  const auto bench = NetworkModel::find_builtin("benchmark");
  const auto cands = models({"N4", "N7"});
  DesignReport first;
  {
    ResultStore log((dir / "runs.jsonl").string(), kDesignResultFormat);
    first = run_design(bench, cands, v, small(), &log);
    EXPECT_EQ(first.reused, 0);
  }
  {
    std::ifstream in(dir / "runs.jsonl");
    int lines = 0;
    for (std::string l; std::getline(in, l);) lines += !l.empty();
    EXPECT_EQ(lines, 3);  // optimised benchmark + 2 candidates
  }
  // A line of an older hisnet's result format is counted as such (and not reused) ...
  {
    std::ofstream(dir / "runs.jsonl", std::ios::app)
        << "{\"format\":\"hisnet-design-result-1\",\"id\":\"N4\"}\n";
  }
  // ... and an interruption can leave a torn last line: it is skipped, not fatal.
  { std::ofstream(dir / "runs.jsonl", std::ios::app) << "{\"format\":\"hisnet-des"; }
  ResultStore log((dir / "runs.jsonl").string(), kDesignResultFormat);
  EXPECT_EQ(log.skipped_lines(), 1);
  EXPECT_EQ(log.older_format_lines(), 1);
  const DesignReport second = run_design(bench, cands, v, small(), &log);
  EXPECT_EQ(second.reused, 3);
  for (std::size_t i = 0; i < cands.size(); ++i) {
    EXPECT_TRUE(second.candidates[i].reused);
    EXPECT_EQ(second.candidates[i].J, first.candidates[i].J);
    EXPECT_EQ(second.candidates[i].values, first.candidates[i].values);
  }
  EXPECT_EQ(second.best, first.best);
  // A different budget is a different configuration: nothing is reused.
  const DesignReport third = run_design(bench, cands, v, small(151), &log);
  EXPECT_EQ(third.reused, 0);
  std::filesystem::remove_all(dir);
}

TEST(DesignCore, ConfigHashChangesWithVehicleLoadCaseAndCandidate) {
  const auto v = VehicleParameters::defaults();
  const auto n4 = NetworkModel::find_builtin("N4");
  const DesignOptions o = small();
  const std::string h = config_hash(v, o, n4, "candidate");
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h, config_hash(v, o, n4, "candidate"));
  auto v2 = v;
  v2.set("m_s", 610);
  EXPECT_NE(h, config_hash(v2, o, n4, "candidate"));
  DesignOptions o2 = o;
  o2.cost.bump.height = 0.06;
  EXPECT_NE(h, config_hash(v, o2, n4, "candidate"));
  EXPECT_NE(h, config_hash(v, o, NetworkModel::find_builtin("N5"), "candidate"));
}

TEST(DesignCore, BadBoundsAndBudgetAreRejectedNamingTheValue) {
  const auto v = VehicleParameters::defaults();
  const auto bench = NetworkModel::find_builtin("benchmark");
  DesignOptions o = small(0);
  try {
    run_design(bench, models({"N4"}), v, o);
    FAIL();
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("budget = 0"), std::string::npos) << e.what();
  }
  DesignBounds b;
  try {
    b.set("I", {1e6, 1e3});
    FAIL();
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("bounds of I"), std::string::npos) << e.what();
  }
  EXPECT_THROW(b.set("X", {1.0, 2.0}), runtime::OptionError);
  EXPECT_THROW(b.set("C_A", {0.0, 1e-9}), runtime::OptionError);
}

TEST(DesignCore, BoundsCanBeOverriddenPerKindAndPerName) {
  const auto v = VehicleParameters::defaults();
  DesignOptions o = small();
  o.bounds.set("C_A", {3e-10, 4e-10});
  o.bounds.set("I", {1e4, 1e5});
  const DesignReport r = run_design(NetworkModel::find_builtin("benchmark"), models({"N4"}), v, o);
  const CandidateResult& c = r.candidates[0];
  EXPECT_GE(c.values.at("C_A"), 3e-10);
  EXPECT_LE(c.values.at("C_A"), 4e-10);
  EXPECT_GE(c.values.at("I"), 1e4);
  EXPECT_LE(c.values.at("I"), 1e5);
  EXPECT_EQ(o.bounds.for_parameter("R1").upper, 1e11);
}

TEST(DesignCore, MechanicalEquivalentsUseTheRollModeArea) {
  const auto v = VehicleParameters::defaults();
  const double A = v.upper_area() + v.lower_area();
  EXPECT_DOUBLE_EQ(roll_mode_area(v), A);
  const auto m = mechanical_equivalents(v, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}, {"C_A", 4e-10}});
  EXPECT_DOUBLE_EQ(m.at("R"), A * A * 1e8);
  EXPECT_DOUBLE_EQ(m.at("I"), A * A * 1e6);
  EXPECT_DOUBLE_EQ(m.at("C"), A * A / 1e-10);
  EXPECT_DOUBLE_EQ(m.at("C_A"), A * A / 4e-10);
}

TEST(DesignCore, ResultJsonRoundTrips) {
  CandidateResult r;
  r.id = "N12";
  r.network = "R + (I | C)";
  r.role = "candidate";
  r.J = 1234.5;
  r.peak_roll_deg = INFINITY;
  r.parameters = {"R", "I", "C", "C_A"};
  r.values = {{"R", 1e8}, {"I", 2e6}, {"C", 3e-11}, {"C_A", 4e-10}};
  r.on_bound = {{"I", "upper"}};
  r.status = "budget_exhausted";
  r.seed = 0xFFFFFFFFFFFFFFFFULL;
  r.config_hash = "0123456789abcdef";
  const CandidateResult back =
      CandidateResult::from_json(nlohmann::json::parse(r.to_json().dump()));
  EXPECT_EQ(back.J, r.J);
  EXPECT_TRUE(std::isinf(back.peak_roll_deg));
  EXPECT_EQ(back.values, r.values);
  EXPECT_EQ(back.on_bound, r.on_bound);
  EXPECT_EQ(back.seed, r.seed);
}

}  // namespace
}  // namespace hisnet::study
