// The design study on the full car (docs/MODEL.md §5.8, `design --vehicle-model full-car`):
// the references, the three extra constraints every feasible design meets, the reported figures
// against a fresh evaluation, the config hash, resume, and what it refuses.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/optimization/point_cost.h"
#include "study/config_hash.h"
#include "study/design_problem.h"
#include "study/design_study.h"
#include "study/pareto_study.h"
#include "study/passive_bound.h"
#include "tests/study/study_candidates.h"

namespace hisnet::study {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;

constexpr double kRadToDeg = 180.0 / M_PI;

DesignOptions full_car_options(int budget = 200) {
  DesignOptions o;
  o.budget = budget;
  o.threads = 1;
  o.seed = 3;
  o.full_car = optimization::FullCarCostOptions{};
  return o;
}

std::vector<DesignCandidate> candidates(const std::vector<std::string>& ids) {
  std::vector<DesignCandidate> out;
  for (const auto& id : ids) out.push_back({NetworkModel::find_builtin(id), "", "", {}});
  return out;
}

TEST(FullCarStudy, EveryFeasibleDesignMeetsTheRollPitchAndWarpConstraintsAsReevaluated) {
  const VehicleParameters v = VehicleParameters::defaults();
  const DesignOptions o = full_car_options();
  const NetworkModel bench = NetworkModel::find_builtin("benchmark");
  const std::vector<DesignCandidate> cands = candidates({"R | C", "C"});
  const DesignReport r = run_design(bench, cands, v, o);
  ASSERT_TRUE(r.benchmark.full_car.has_value());
  const FullCarFigures ref = *r.benchmark.full_car;
  EXPECT_GT(ref.peak_pitch_deg, 0.5);
  EXPECT_GT(ref.warp, 2e4);

  const optimization::DesignEvaluator e(v, o.cost, *o.full_car);
  runtime::ChannelWorkspace ws;
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const CandidateResult& c = r.candidates[i];
    ASSERT_TRUE(c.full_car.has_value()) << c.id;
    if (!c.feasible) continue;
    EXPECT_LE(c.peak_roll_deg, r.theta_ref_deg * (1 + 1e-9)) << c.id;
    EXPECT_LE(c.full_car->peak_pitch_deg, ref.peak_pitch_deg * (1 + 1e-9)) << c.id;
    EXPECT_LE(c.full_car->warp, ref.warp * (1 + 1e-9)) << c.id;
    // The reported figures are those of the full car at the reported values.
    const optimization::PointCost p = optimization::evaluate_point(
        cands[i].model, v, e, bound_values(cands[i].model, c), ws, o.max_pole_magnitude);
    ASSERT_TRUE(p.ok) << p.message;
    EXPECT_DOUBLE_EQ(p.J, c.J) << c.id;
    EXPECT_DOUBLE_EQ(p.peak_pitch * kRadToDeg, c.full_car->peak_pitch_deg) << c.id;
    EXPECT_DOUBLE_EQ(p.warp, c.full_car->warp) << c.id;
  }
  // R | C stiffens roll dynamically and not statically: it beats the benchmark within all three
  // constraints (a network of constant stiffness, C, has almost no room: §5.8).
  ASSERT_TRUE(r.best.has_value());
  EXPECT_EQ(r.candidates[*r.best].network, "R | C");
  EXPECT_LT(r.candidates[*r.best].J, r.benchmark.J);
}

// Families and limits: a family member that realises its representative's optimum, and a
// candidate whose optimum is a limit, carry the full car's figures of the design they stand for.
TEST(FullCarStudy, FamilyMembersAndLimitOptimaCarryTheFullCarsFigures) {
  const VehicleParameters v = VehicleParameters::defaults();
  const DesignOptions o = full_car_options(150);
  const std::vector<DesignCandidate> cands = testing::standard_candidates(true);
  const DesignReport r = run_design(NetworkModel::find_builtin("benchmark"), cands, v, o);
  const optimization::DesignEvaluator e(v, o.cost, *o.full_car);
  runtime::ChannelWorkspace ws;
  int members = 0, limits = 0;
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const CandidateResult& c = r.candidates[i];
    ASSERT_TRUE(c.full_car.has_value()) << c.id;
    if (!c.feasible) continue;
    // Against the benchmark's row, to the rounding of one more evaluation of the same point.
    EXPECT_LE(c.full_car->peak_pitch_deg, r.benchmark.full_car->peak_pitch_deg * (1 + 1e-9))
        << c.id;
    EXPECT_LE(c.full_car->warp, r.benchmark.full_car->warp * (1 + 1e-9)) << c.id;
    if (c.at_limit) {
      ++limits;
      const std::size_t k = realising_candidate(r, i);
      ASSERT_TRUE(r.candidates[k].full_car.has_value());
      EXPECT_EQ(c.full_car->warp, r.candidates[k].full_car->warp) << c.id;
      EXPECT_EQ(c.full_car->peak_pitch_deg, r.candidates[k].full_car->peak_pitch_deg) << c.id;
    } else if (c.family_optimum) {
      ++members;
      const optimization::PointCost p = optimization::evaluate_point(
          cands[i].model, v, e, bound_values(cands[i].model, c), ws, o.max_pole_magnitude);
      ASSERT_TRUE(p.ok) << c.id << ": " << p.message;
      EXPECT_DOUBLE_EQ(p.warp, c.full_car->warp) << c.id;
      EXPECT_DOUBLE_EQ(p.peak_pitch * kRadToDeg, c.full_car->peak_pitch_deg) << c.id;
    }
  }
  EXPECT_GT(members, 0);
  EXPECT_GT(limits, 0);
}

TEST(FullCarStudy, TheFullCarIsAnotherConfigurationAndItsResultsRoundTrip) {
  const VehicleParameters v = VehicleParameters::defaults();
  const NetworkModel m = NetworkModel::find_builtin("R | C");
  DesignOptions half = full_car_options();
  half.full_car.reset();
  DesignOptions per = full_car_options();
  per.full_car->layout = optimization::FullCarLayout::kPerAxle;
  const std::string a = config_hash(v, half, m, "candidate", "N7");
  const std::string b = config_hash(v, full_car_options(), m, "candidate", "N7");
  const std::string c = config_hash(v, per, m, "candidate", "N7");
  EXPECT_NE(a, b);
  EXPECT_NE(b, c);

  CandidateResult r;
  r.id = "N7";
  r.role = "candidate";
  r.network = "R | C";
  r.status = "converged";
  r.full_car = FullCarFigures{2.5, 20466.0};
  const CandidateResult back = CandidateResult::from_json(r.to_json());
  ASSERT_TRUE(back.full_car.has_value());
  EXPECT_EQ(back.full_car->peak_pitch_deg, 2.5);
  EXPECT_EQ(back.full_car->warp, 20466.0);
  r.full_car.reset();
  EXPECT_FALSE(CandidateResult::from_json(r.to_json()).full_car.has_value());
  EXPECT_FALSE(r.to_json().contains("full_car"));
}

TEST(FullCarStudy, ASecondRunReusesEveryStoredResult) {
  const VehicleParameters v = VehicleParameters::defaults();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hisnet-full-car-study-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const NetworkModel bench = NetworkModel::find_builtin("benchmark");
  const DesignOptions o = full_car_options(60);
  DesignReport first, second;
  {
    ResultStore log((dir / "runs.jsonl").string(), kDesignResultFormat);
    first = run_design(bench, candidates({"R | C"}), v, o, &log);
  }
  {
    ResultStore log((dir / "runs.jsonl").string(), kDesignResultFormat);
    second = run_design(bench, candidates({"R | C"}), v, o, &log);
  }
  EXPECT_EQ(second.reused, 2);  // the optimised benchmark and the candidate
  EXPECT_EQ(second.candidates[0].J, first.candidates[0].J);
  ASSERT_TRUE(second.candidates[0].full_car.has_value());
  EXPECT_EQ(second.candidates[0].full_car->warp, first.candidates[0].full_car->warp);
  std::filesystem::remove_all(dir);
}

TEST(FullCarStudy, TheFullCarsPointHasThreeMoreScaledConstraints) {
  optimization::PointCost c;
  c.ok = true;
  c.J = 1800;
  c.roll_max = 0.04;
  c.roll_min = -0.01;
  c.full_car = true;
  c.pitch_max = 0.001;
  c.pitch_min = -0.05;
  c.warp = 21000;
  const optimization::Evaluation e = scaled_evaluation(c, 2000, 0.04, true, {0.04, 20000});
  ASSERT_EQ(e.g_extra.size(), 4u);
  EXPECT_DOUBLE_EQ(e.g, 0.0);
  EXPECT_DOUBLE_EQ(e.g_extra[1], (0.001 - 0.04) / 0.04);
  EXPECT_DOUBLE_EQ(e.g_extra[2], (0.05 - 0.04) / 0.04);
  EXPECT_DOUBLE_EQ(e.g_extra[3], (21000.0 - 20000.0) / 20000.0);
  c.full_car = false;
  EXPECT_EQ(scaled_evaluation(c, 2000, 0.04, true).g_extra.size(), 1u);
  c.full_car = true;
  EXPECT_THROW((void)scaled_evaluation(c, 2000, 0.04, true), InternalError);
}

TEST(FullCarStudy, ParetoFrontsOfAFullCarStudyAreRefused) {
  DesignReport design;
  design.options = full_car_options();
  try {
    (void)run_pareto(design, NetworkModel::find_builtin("benchmark"), {}, {}, ParetoOptions{},
                     nullptr, {});
    ADD_FAILURE() << "a full-car design's Pareto fronts were accepted";
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("full car"), std::string::npos) << e.what();
  }
}

TEST(FullCarStudy, APassiveBoundOfAFullCarStudyIsRefused) {
  DesignReport design;
  design.options = full_car_options();
  try {
    (void)run_bound(design, {}, BoundOptions{});
    ADD_FAILURE() << "a full-car design's bound was accepted";
  } catch (const runtime::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("full car"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hisnet::study
