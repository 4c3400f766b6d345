#pragma once
/// \file
/// Compact, exact text for doubles in error messages and reports.

#include <string>

namespace hisnet::runtime {

/// Shortest decimal text that reads back to the same double, with a compact exponent:
/// -5 -> "-5", 1e8 -> "1e8", 3.7e-10 -> "3.7e-10", NaN -> "nan".
std::string format_number(double value);

}  // namespace hisnet::runtime
