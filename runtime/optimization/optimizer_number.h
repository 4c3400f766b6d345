#pragma once
/// \file
/// Internal to the optimiser: how its messages write a number (6 significant digits), shared by
/// the options' checks, the run state and the final status.

#include <sstream>
#include <string>

namespace hisnet::optimization::detail {

inline std::string message_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace hisnet::optimization::detail
