#include "runtime/optimization/optimizer_status.h"

#include <sstream>

#include "runtime/optimization/optimizer_number.h"

namespace hisnet::optimization {

std::string result_name(nlopt_result r) {
  const char* s = nlopt_result_to_string(r);
  return s ? s : "NLOPT_RESULT_" + std::to_string(static_cast<int>(r));
}

bool is_nlopt_failure(nlopt_result r) {
  return r == NLOPT_FAILURE || r == NLOPT_INVALID_ARGS || r == NLOPT_OUT_OF_MEMORY;
}

FinalStatus final_status(const StatusInputs& in) {
  const std::string counts = " after " + std::to_string(in.evaluations) + " evaluations";
  const std::string time_limit =
      "time limit of " + detail::message_number(in.max_seconds) + " s reached" + counts;
  if (in.stop == StopReason::kObjectiveFailed) {
    return {OptimizeStatus::kObjectiveFailed, "stopped: the " + in.stop_message + counts};
  }
  if (in.nlopt_failed) {
    return {OptimizeStatus::kNloptFailure, "NLopt failed: " + in.nlopt_message + counts};
  }
  if (!in.feasible) {
    return {OptimizeStatus::kNoFeasiblePoint,
            "no feasible point found" + counts +
                (in.evaluated ? "; least infeasible g = " + detail::message_number(in.g)
                              : "; no point could be evaluated") +
                (in.first_failure.empty() ? "" : "; first failure: " + in.first_failure)};
  }
  if (in.stop == StopReason::kTime) return {OptimizeStatus::kTimeLimit, time_limit};
  if (in.stop == StopReason::kBudget || in.last_result == NLOPT_MAXEVAL_REACHED) {
    return {OptimizeStatus::kBudgetExhausted, "evaluation budget used" + counts};
  }
  if (in.last_result == NLOPT_MAXTIME_REACHED) return {OptimizeStatus::kTimeLimit, time_limit};
  if (in.last_result == NLOPT_ROUNDOFF_LIMITED) {
    return {OptimizeStatus::kRoundoffLimited, "local polish stopped on round-off" + counts};
  }
  if (in.last_result == NLOPT_FAILURE) {  // a gradient stage's soft failure (docs/DESIGN.md)
    return {OptimizeStatus::kRoundoffLimited,
            "the last gradient run stopped without progress (NLOPT_FAILURE, e.g. a failed "
            "line search at a kink)" +
                counts};
  }
  return {OptimizeStatus::kConverged, "converged (" + result_name(in.last_result) + ")" + counts};
}

}  // namespace hisnet::optimization
