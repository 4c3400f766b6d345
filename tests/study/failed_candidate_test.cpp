// A candidate that fails does not stop the study (docs/DESIGN.md, "A candidate that fails"):
// it is reported "failed" with the message, the others are computed (those that start from it
// from their own starts), and a rerun retries it and what started without it. The failure is
// injected with the test hook $HISNET_TEST_FAIL_CANDIDATES (study/study_job.h).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "study/design_study.h"
#include "study/study_job.h"
#include "tests/study/study_candidates.h"

namespace hisnet::study {
namespace {

namespace fs = std::filesystem;
using runtime::NetworkModel;
using runtime::VehicleParameters;

DesignOptions small() {
  DesignOptions o;
  o.budget = 200;
  o.set_evaluations = 70;
  o.max_sets = 3;
  o.threads = 2;
  o.seed = 5;
  return o;
}

// Sets the fault injection for one scope.
struct InjectedFault {
  explicit InjectedFault(const char* ids) { ::setenv(detail::kFaultInjectionVariable, ids, 1); }
  ~InjectedFault() { ::unsetenv(detail::kFaultInjectionVariable); }
};

const CandidateResult& by_id(const DesignReport& r, const std::string& id) {
  for (const CandidateResult& c : r.candidates) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no candidate " + id);
}

DesignReport study(ResultStore* store = nullptr) {
  return run_design(NetworkModel::find_builtin("benchmark"), testing::standard_candidates(true),
                    VehicleParameters::defaults(), small(), store);
}

TEST(FailedCandidate, IsReportedFailedWithItsMessageAndTheStudyGoesOn) {
  DesignReport r;
  {
    const InjectedFault fault("N2");
    r = study();  // does not throw
  }
  const CandidateResult& n2 = by_id(r, "N2");
  EXPECT_EQ(n2.status, "failed");
  EXPECT_NE(n2.message.find("fault injected"), std::string::npos) << n2.message;
  EXPECT_FALSE(n2.feasible);
  ASSERT_TRUE(r.best.has_value());
  EXPECT_NE(*r.best, 1u);  // N2 (index 1) is never the best
  for (const CandidateResult& c : r.candidates) {
    // Every job, the failed one too, carries the CPU time of its thread: one thread, so never
    // more than the study's wall time.
    EXPECT_GE(c.cpu_seconds, 0.0) << c.id;
    EXPECT_LE(c.cpu_seconds, r.seconds) << c.id;
    if (c.id == "N2") continue;
    EXPECT_TRUE(usable_status(c.status)) << c.id << ": " << c.status << " " << c.message;
  }
  // N4 = R + I and N5 = R | I contain N2 = I as a limit, N8 is of N2's family: they ran from
  // their own starts and say so.
  for (const char* id : {"N4", "N5", "N8"}) {
    const CandidateResult& c = by_id(r, id);
    EXPECT_TRUE(c.feasible) << id;
    EXPECT_NE(c.message.find("started without the result of N2"), std::string::npos)
        << id << ": " << c.message;
  }
  ASSERT_TRUE(r.best.has_value());
}

TEST(FailedCandidate, ARerunRetriesItAndWhatStartedWithoutIt) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("hisnet-failed-candidate-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "runs.jsonl").string();
  std::string n2_hash;
  {
    ResultStore log(path, kDesignResultFormat);
    const InjectedFault fault("N2");
    n2_hash = by_id(study(&log), "N2").config_hash;
  }
  ResultStore log(path, kDesignResultFormat);
  const auto stored = log.find(n2_hash);  // the failure is on record, with its message
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->at("status"), "failed");
  const DesignReport second = study(&log);
  EXPECT_FALSE(by_id(second, "N2").reused);
  EXPECT_TRUE(usable_status(by_id(second, "N2").status));
  for (const char* id : {"N4", "N5", "N8"}) {
    EXPECT_FALSE(by_id(second, id).reused) << id << " started without N2: recomputed";
    EXPECT_EQ(by_id(second, id).message.find("started without"), std::string::npos) << id;
  }
  for (const char* id : {"N1", "N3", "N7"}) {
    EXPECT_TRUE(by_id(second, id).reused) << id << " does not depend on N2";
  }
  EXPECT_GT(second.reused, 0);
  EXPECT_EQ(log.find(n2_hash)->at("status"), by_id(second, "N2").status);  // the last one wins
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hisnet::study
