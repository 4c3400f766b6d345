#include "runtime/optimization/optimizer_status.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace hisnet::optimization {
namespace {

StatusInputs feasible_after(nlopt_result last) {
  StatusInputs in;
  in.last_result = last;
  in.feasible = true;
  in.evaluated = true;
  in.evaluations = 42;
  in.max_seconds = 600.0;
  return in;
}

struct Row {
  const char* name;
  StatusInputs in;
  OptimizeStatus expected;
  const char* message;  ///< the whole expected message
};

std::vector<Row> rows() {
  std::vector<Row> t;
  {
    StatusInputs in = feasible_after(NLOPT_FORCED_STOP);
    in.stop = StopReason::kObjectiveFailed;
    in.stop_message = "evaluation at (x = 1) threw: boom";
    in.nlopt_failed = true;  // the objective's failure comes first
    in.feasible = false;
    t.push_back({"objective failure wins over everything", in, OptimizeStatus::kObjectiveFailed,
                 "stopped: the evaluation at (x = 1) threw: boom after 42 evaluations"});
  }
  {
    StatusInputs in = feasible_after(NLOPT_INVALID_ARGS);
    in.nlopt_failed = true;
    in.nlopt_message = "GN_ISRES returned INVALID_ARGS: bad";
    in.feasible = false;
    t.push_back({"NLopt failure wins over infeasibility", in, OptimizeStatus::kNloptFailure,
                 "NLopt failed: GN_ISRES returned INVALID_ARGS: bad after 42 evaluations"});
  }
  {
    StatusInputs in = feasible_after(NLOPT_XTOL_REACHED);
    in.feasible = false;
    in.g = 0.25;
    in.stop = StopReason::kBudget;
    t.push_back({"infeasible with an evaluated point", in, OptimizeStatus::kNoFeasiblePoint,
                 "no feasible point found after 42 evaluations; least infeasible g = 0.25"});
  }
  {
    StatusInputs in = feasible_after(NLOPT_XTOL_REACHED);
    in.feasible = false;
    in.evaluated = false;
    in.first_failure = "evaluation at (x = 1): unstable";
    t.push_back({"nothing could be evaluated", in, OptimizeStatus::kNoFeasiblePoint,
                 "no feasible point found after 42 evaluations; no point could be evaluated; "
                 "first failure: evaluation at (x = 1): unstable"});
  }
  {
    StatusInputs in = feasible_after(NLOPT_MAXEVAL_REACHED);
    in.stop = StopReason::kTime;  // our clock before NLopt's count
    t.push_back({"our time limit", in, OptimizeStatus::kTimeLimit,
                 "time limit of 600 s reached after 42 evaluations"});
  }
  {
    StatusInputs in = feasible_after(NLOPT_XTOL_REACHED);
    in.stop = StopReason::kBudget;
    t.push_back({"our budget", in, OptimizeStatus::kBudgetExhausted,
                 "evaluation budget used after 42 evaluations"});
  }
  t.push_back({"NLopt's budget", feasible_after(NLOPT_MAXEVAL_REACHED),
               OptimizeStatus::kBudgetExhausted, "evaluation budget used after 42 evaluations"});
  t.push_back({"NLopt's time limit", feasible_after(NLOPT_MAXTIME_REACHED),
               OptimizeStatus::kTimeLimit, "time limit of 600 s reached after 42 evaluations"});
  t.push_back({"round-off", feasible_after(NLOPT_ROUNDOFF_LIMITED),
               OptimizeStatus::kRoundoffLimited,
               "local polish stopped on round-off after 42 evaluations"});
  t.push_back({"a gradient stage's soft failure", feasible_after(NLOPT_FAILURE),
               OptimizeStatus::kRoundoffLimited,
               "the last gradient run stopped without progress (NLOPT_FAILURE, e.g. a failed "
               "line search at a kink) after 42 evaluations"});
  t.push_back({"tolerance met", feasible_after(NLOPT_XTOL_REACHED), OptimizeStatus::kConverged,
               "converged (XTOL_REACHED) after 42 evaluations"});
  t.push_back({"NLopt's plain success", feasible_after(NLOPT_SUCCESS), OptimizeStatus::kConverged,
               "converged (SUCCESS) after 42 evaluations"});
  return t;
}

TEST(OptimizerStatus, IsAPureFunctionOfHowTheRunEnded) {
  for (const Row& row : rows()) {
    const FinalStatus s = final_status(row.in);
    EXPECT_EQ(s.status, row.expected) << row.name << ": " << to_string(s.status);
    EXPECT_EQ(s.message, row.message) << row.name;
    const FinalStatus again = final_status(row.in);
    EXPECT_EQ(again.status, s.status) << row.name;
    EXPECT_EQ(again.message, s.message) << row.name;
  }
}

TEST(OptimizerStatus, TheTableCoversEveryStatus) {
  std::set<OptimizeStatus> covered;
  for (const Row& row : rows()) covered.insert(row.expected);
  for (int k = 0; k <= static_cast<int>(OptimizeStatus::kNloptFailure); ++k) {
    EXPECT_TRUE(covered.count(static_cast<OptimizeStatus>(k)))
        << to_string(static_cast<OptimizeStatus>(k)) << " has no row";
  }
}

TEST(OptimizerStatus, OnlyNloptsOwnErrorsCountAsItsFailures) {
  EXPECT_TRUE(is_nlopt_failure(NLOPT_FAILURE));
  EXPECT_TRUE(is_nlopt_failure(NLOPT_INVALID_ARGS));
  EXPECT_TRUE(is_nlopt_failure(NLOPT_OUT_OF_MEMORY));
  EXPECT_FALSE(is_nlopt_failure(NLOPT_FORCED_STOP));
  EXPECT_FALSE(is_nlopt_failure(NLOPT_ROUNDOFF_LIMITED));
  EXPECT_FALSE(is_nlopt_failure(NLOPT_MAXEVAL_REACHED));
}

}  // namespace
}  // namespace hisnet::optimization
