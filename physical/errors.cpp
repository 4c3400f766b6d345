#include "physical/errors.h"

#include "runtime/numerics/number_format.h"

namespace hisnet::physical {
namespace {

std::string describe(const std::string& context, double time, const std::string& flag_name,
                     const std::string& cvode_message,
                     const std::vector<std::pair<std::string, double>>& state) {
  std::string text = context + ": CVODE failed at t = " + runtime::format_number(time) + " s (" +
                     flag_name + "): " + (cvode_message.empty() ? "no message" : cvode_message);
  text += "; state:";
  for (std::size_t i = 0; i < state.size(); ++i)
    text += (i == 0 ? " " : ", ") + state[i].first + "=" + runtime::format_number(state[i].second);
  return text;
}

}  // namespace

SolverError::SolverError(const std::string& context, double time, int flag, std::string flag_name,
                         std::string cvode_message,
                         std::vector<std::pair<std::string, double>> state)
    : InternalError(describe(context, time, flag_name, cvode_message, state)),
      time_(time),
      flag_(flag),
      flag_name_(std::move(flag_name)),
      cvode_message_(std::move(cvode_message)),
      state_(std::move(state)) {}

}  // namespace hisnet::physical
