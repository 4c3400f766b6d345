#include "study/pareto_front.h"
#include "study/pareto_study.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/optimization/point_cost.h"

namespace hisnet::study {
namespace {

using runtime::NetworkModel;
using runtime::VehicleParameters;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<DesignCandidate> models(const std::vector<std::string>& ids) {
  std::vector<DesignCandidate> out;
  for (const auto& id : ids) out.push_back({NetworkModel::find_builtin(id), "", "", {}});
  return out;
}

DesignOptions small_study() {
  DesignOptions o;
  o.budget = 1500;
  o.threads = 2;
  o.seed = 3;
  return o;
}

ParetoOptions small_front() {
  ParetoOptions p;
  p.points = 5;
  p.roll_low = 0.9;
  p.roll_high = 1.1;
  p.point_evaluations = 200;
  return p;
}

// The study and the fronts of N7 and N17 (a few seconds), shared by the tests below.
struct Fixture {
  VehicleParameters vehicle = VehicleParameters::defaults();
  NetworkModel bench = NetworkModel::find_builtin("benchmark");
  std::vector<DesignCandidate> cands = models({"N7", "N17"});
  DesignReport design = run_design(bench, cands, vehicle, small_study());
  ParetoReport pareto = run_pareto(design, bench, cands, {0, 1}, small_front());
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

TEST(ParetoOptions, TheGridIsAscendingAndHoldsTheBenchmarksRollExactly) {
  ParetoOptions o;
  o.points = 4;
  o.roll_low = 0.8;
  o.roll_high = 1.3;  // 0.8, 0.9667, 1.133, 1.3: misses 1
  const std::vector<double> r = o.roll_ratios();
  ASSERT_EQ(r.size(), 5u);
  EXPECT_TRUE(std::is_sorted(r.begin(), r.end()));
  EXPECT_EQ(std::count(r.begin(), r.end(), 1.0), 1);
  o.points = 3;
  o.roll_high = 1.2;  // 0.8, 1, 1.2: 1 is on the grid, not added twice
  EXPECT_EQ(o.roll_ratios().size(), 3u);
  EXPECT_EQ(o.roll_ratios()[1], 1.0);
}

TEST(ParetoOptions, BadValuesNameTheFieldAndTheRange) {
  const auto message = [](ParetoOptions o) {
    try {
      o.validate();
    } catch (const runtime::OptionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ParetoOptions o;
  o.points = 2;
  EXPECT_NE(message(o).find("points"), std::string::npos) << message(o);
  o = {};
  o.roll_low = 1.2;
  EXPECT_NE(message(o).find("roll_low"), std::string::npos) << message(o);
  o = {};
  o.roll_high = 0.9;
  EXPECT_NE(message(o).find("roll_high"), std::string::npos) << message(o);
  o = {};
  o.point_evaluations = 5;
  EXPECT_NE(message(o).find("point_evaluations"), std::string::npos) << message(o);
}

TEST(ParetoFront, PassesThroughTheSingleObjectiveDesignAtTheBenchmarksRoll) {
  const Fixture& f = fixture();
  ASSERT_EQ(f.pareto.fronts.size(), 3u);
  EXPECT_EQ(f.pareto.fronts[0].id, "optimised_benchmark");
  EXPECT_DOUBLE_EQ(f.pareto.fronts[0].anchor().J, f.design.optimised_benchmark.J);
  for (std::size_t i = 0; i < 2; ++i) {
    const ParetoFront& front = f.pareto.fronts[i + 1];
    EXPECT_EQ(front.id, f.design.candidates[i].id);
    EXPECT_DOUBLE_EQ(front.anchor().J, f.design.candidates[i].J) << front.id;
    EXPECT_EQ(front.anchor().source, "design");
  }
}

TEST(ParetoFront, EveryPointHonoursItsLimitAndJNeverRisesAsTheLimitLoosens) {
  const Fixture& f = fixture();
  for (const ParetoFront& front : f.pareto.fronts) {
    ASSERT_EQ(front.points.size(), 5u);
    for (std::size_t k = 0; k < front.points.size(); ++k) {
      const FrontPoint& p = front.points[k];
      ASSERT_TRUE(p.feasible) << front.id << " r = " << p.roll_ratio;
      EXPECT_LE(p.peak_roll, p.roll_limit) << front.id << " r = " << p.roll_ratio;
      if (k > 0) {
        EXPECT_LE(p.J, front.points[k - 1].J) << front.id << " r = " << p.roll_ratio;
      }
    }
    // A looser limit than the benchmark's buys a lower J on every front (the constraint binds).
    EXPECT_LT(front.points.back().J, front.anchor().J) << front.id;
    EXPECT_GT(front.points.front().J, front.anchor().J) << front.id;
  }
}

TEST(ParetoFront, ReportedValuesReproduceTheReportedCostWhenEvaluatedAgain) {
  const Fixture& f = fixture();
  const optimization::DesignEvaluator evaluator(f.vehicle, f.design.options.cost);
  runtime::ChannelWorkspace ws;
  for (std::size_t i = 0; i < 2; ++i) {
    const ParetoFront& front = f.pareto.fronts[i + 1];
    const NetworkModel& model = f.cands[i].model;
    for (const FrontPoint& p : front.points) {
      // The study's own point and a limit's may hold 0 or inf (an element that vanishes).
      if (p.source == "design" || p.source.rfind("limit ", 0) == 0) continue;
      const optimization::PointCost c = optimization::evaluate_point(
          model, f.vehicle, evaluator, model.bind(f.vehicle, p.values), ws, 1e6);
      ASSERT_TRUE(c.ok) << c.message;
      EXPECT_NEAR(c.J, p.J, 1e-9 * p.J) << front.id << " r = " << p.roll_ratio;
      EXPECT_NEAR(c.peak_roll, p.peak_roll, 1e-12) << front.id << " r = " << p.roll_ratio;
    }
  }
}

TEST(ParetoEnvelope, IsTheLeastJOfAnyFrontAtEachLimitWithItsOwner) {
  const Fixture& f = fixture();
  ASSERT_EQ(f.pareto.envelope.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    double least = kInf;
    for (const ParetoFront& front : f.pareto.fronts) least = std::min(least, front.points[k].J);
    // Fronts within 1e-9 of each other tie, and the one listed first owns the point.
    EXPECT_NEAR(f.pareto.envelope[k].J, least, 1e-9 * least);
    bool owner_attains = false;
    for (const ParetoFront& front : f.pareto.fronts) {
      owner_attains |=
          front.id == f.pareto.envelope[k].owner && front.points[k].J == f.pareto.envelope[k].J;
    }
    EXPECT_TRUE(owner_attains) << k;
  }
  ASSERT_FALSE(f.pareto.pareto_optimal.empty());
  EXPECT_EQ(f.pareto.pareto_optimal.front(), f.pareto.envelope.front().owner);
}

ParetoFront synthetic(const std::string& id, std::vector<double> J) {
  ParetoFront f;
  f.id = id;
  for (std::size_t k = 0; k < J.size(); ++k) {
    FrontPoint p;
    p.roll_ratio = 0.9 + 0.1 * static_cast<double>(k);
    p.feasible = std::isfinite(J[k]);
    p.J = J[k];
    f.points.push_back(p);
  }
  return f;
}

TEST(ParetoEnvelope, OwnershipChangesHandsWhereTheFrontsCross) {
  const std::vector<EnvelopePoint> e =
      envelope_of({synthetic("A", {kInf, 10, 8}), synthetic("B", {12, 11, 7})});
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].owner, "B");  // A has no feasible point under the tightest limit
  EXPECT_EQ(e[1].owner, "A");
  EXPECT_EQ(e[2].owner, "B");
  EXPECT_EQ(pareto_optimal_ids(e), (std::vector<std::string>{"B", "A"}));
  const std::vector<EnvelopePoint> none = envelope_of({synthetic("A", {kInf})});
  EXPECT_TRUE(none[0].owner.empty());
  EXPECT_TRUE(pareto_optimal_ids(none).empty());
}

TEST(ParetoEnvelope, FrontsOnDifferentGridsAreRefused) {
  EXPECT_THROW(envelope_of({synthetic("A", {1, 2}), synthetic("B", {1, 2, 3})}),
               runtime::ModelError);
}

TEST(ParetoStudy, AStoredFrontIsReusedAndEqualsTheComputedOne) {
  const Fixture& f = fixture();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hisnet-pareto-store-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "fronts.jsonl").string();
  const std::vector<DesignCandidate> one{f.cands[1]};
  DesignReport design = f.design;  // N17 alone: its result, its candidate
  design.candidates = {f.design.candidates[1]};
  ParetoReport first, again;
  {
    ResultStore store(path, kParetoFrontFormat);
    first = run_pareto(design, f.bench, one, {0}, small_front(), &store);
  }
  {
    ResultStore store(path, kParetoFrontFormat);
    again = run_pareto(design, f.bench, one, {0}, small_front(), &store);
  }
  EXPECT_EQ(first.reused, 0);
  EXPECT_EQ(again.reused, 2);
  ASSERT_EQ(again.fronts.size(), first.fronts.size());
  for (std::size_t i = 0; i < first.fronts.size(); ++i) {
    for (std::size_t k = 0; k < first.fronts[i].points.size(); ++k) {
      EXPECT_DOUBLE_EQ(again.fronts[i].points[k].J, first.fronts[i].points[k].J);
    }
  }
  // Other options are another front: nothing reused.
  ParetoOptions other = small_front();
  other.roll_high = 1.2;
  ResultStore store(path, kParetoFrontFormat);
  EXPECT_EQ(run_pareto(design, f.bench, one, {0}, other, &store).reused, 0);
  std::filesystem::remove_all(dir);
}

TEST(ParetoStudy, AFrontStoredWithoutItsLimitsFrontsIsRecomputedWhenTheyAreSwept) {
  // N17 = C | (R + I) contains N7 = R | C (I -> 0). Swept alone, N17's front cannot adopt N7's;
  // a later run that sweeps both must not reuse it.
  const Fixture& f = fixture();
  std::vector<DesignCandidate> cands = f.cands;
  cands[1].limits = {LimitLink{0, "I", false, {{"R", "R"}, {"C", "C"}, {"C_A", "C_A"}}}};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hisnet-pareto-limits-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "fronts.jsonl").string();
  {
    ResultStore store(path, kParetoFrontFormat);
    EXPECT_EQ(run_pareto(f.design, f.bench, cands, {1}, small_front(), &store).reused, 0);
  }
  ResultStore store(path, kParetoFrontFormat);
  const ParetoReport both = run_pareto(f.design, f.bench, cands, {0, 1}, small_front(), &store);
  EXPECT_EQ(both.reused, 1);  // the optimised benchmark's only
  // And N17's front is nowhere worse than N7's.
  for (std::size_t k = 0; k < both.fronts[1].points.size(); ++k) {
    EXPECT_LE(both.fronts[2].points[k].J, both.fronts[1].points[k].J) << k;
  }
  std::filesystem::remove_all(dir);
}

TEST(ParetoStudy, ACandidateIndexOutOfRangeIsRefused) {
  const Fixture& f = fixture();
  EXPECT_THROW(run_pareto(f.design, f.bench, f.cands, {5}, small_front()), runtime::OptionError);
}

}  // namespace
}  // namespace hisnet::study
