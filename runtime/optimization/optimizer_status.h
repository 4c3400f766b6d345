#pragma once
/// \file
/// The final OptimizeStatus of optimize() and its message, as a pure function of how the run
/// ended (docs/DESIGN.md "The optimiser"). Internal to hisnet_optimization.

#include <nlopt.h>

#include <string>

#include "runtime/optimization/optimizer.h"

namespace hisnet::optimization {

/// Why the run's callback refused further evaluations (the first reason wins).
enum class StopReason {
  kNone,             ///< not stopped: every stage ended on its own
  kBudget,           ///< max_evaluations reached
  kTime,             ///< max_seconds reached
  kObjectiveFailed,  ///< the evaluation function threw or returned a malformed evaluation
};

/// Everything the final status depends on.
struct StatusInputs {
  StopReason stop = StopReason::kNone;
  std::string stop_message;  ///< with kObjectiveFailed: what the evaluation did
  /// A stage failed inside NLopt (invalid arguments, out of memory, a derivative-free stage's
  /// generic failure) while the run was not stopped; nlopt_message says which and why.
  bool nlopt_failed = false;
  std::string nlopt_message;
  nlopt_result last_result = NLOPT_SUCCESS;  ///< of the last stage that ran
  bool feasible = false;                     ///< the reported point, after the re-check
  bool evaluated = false;                    ///< the reported point could be evaluated (ok)
  double g = 0.0;                            ///< its largest constraint value
  std::string first_failure;
  int evaluations = 0;
  double max_seconds = 0.0;
};

struct FinalStatus {
  OptimizeStatus status = OptimizeStatus::kNloptFailure;
  std::string message;
};

/// In order of precedence: the objective failed; NLopt failed; no feasible point; the time or
/// the budget stopped the run (ours first, then NLopt's MAXEVAL/MAXTIME); round-off (or a
/// gradient stage's soft NLOPT_FAILURE) ended the last stage; else converged.
FinalStatus final_status(const StatusInputs& in);

/// NLopt's name of a result ("MAXEVAL_REACHED"), or NLOPT_RESULT_<code> for an unknown one.
std::string result_name(nlopt_result r);

/// NLopt's hard failures (NLOPT_FAILURE, NLOPT_INVALID_ARGS, NLOPT_OUT_OF_MEMORY).
bool is_nlopt_failure(nlopt_result r);

}  // namespace hisnet::optimization
