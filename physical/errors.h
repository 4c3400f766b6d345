#pragma once
/// \file
/// Errors of the physical layer. Bad parameters and options use runtime::ParameterError and
/// runtime::OptionError (name, value, allowed range); a failed integration is a SolverError that
/// carries the time, the full state and CVODE's own message (an internal error of the one
/// hierarchy, network/errors.h: a solver that failed).

#include <string>
#include <utility>
#include <vector>

#include "network/errors.h"

namespace hisnet::physical {

/// CVODE (or the model's right-hand side) could not continue the integration.
class SolverError : public InternalError {
 public:
  /// what() reads "<context>: CVODE failed at t = <time> s (<flag name>): <cvode message>;
  /// state: name=value, ...".
  SolverError(const std::string& context, double time, int flag, std::string flag_name,
              std::string cvode_message, std::vector<std::pair<std::string, double>> state);

  double time() const { return time_; }
  int flag() const { return flag_; }
  const std::string& flag_name() const { return flag_name_; }
  const std::string& cvode_message() const { return cvode_message_; }
  const std::vector<std::pair<std::string, double>>& state() const { return state_; }

 private:
  double time_;
  int flag_;
  std::string flag_name_;
  std::string cvode_message_;
  std::vector<std::pair<std::string, double>> state_;
};

}  // namespace hisnet::physical
