#pragma once
/// \file
/// Range checks with uniform messages: "<name> = <value> is out of range [lo, hi] (unit)".

#include <string>
#include <string_view>

namespace hisnet::runtime {

/// An interval of allowed values; open ends exclude the bound (e.g. a step must be > 0).
struct Interval {
  double lo;
  double hi;
  bool lo_open = false;
  bool hi_open = false;
};

/// True when value is finite and inside the interval.
bool in_interval(double value, const Interval& range);

/// "<name> = <value> is out of range [lo, hi] (unit)" or "... is not finite; allowed ...".
std::string out_of_range_message(std::string_view name, double value, const Interval& range,
                                 std::string_view unit);

/// Throws Error(out_of_range_message(...)) unless value is finite and inside the interval.
template <class Error>
void require_in_interval(std::string_view name, double value, const Interval& range,
                         std::string_view unit) {
  if (!in_interval(value, range)) throw Error(out_of_range_message(name, value, range, unit));
}

}  // namespace hisnet::runtime
