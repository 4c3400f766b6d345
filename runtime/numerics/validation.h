#pragma once
/// \file
/// Range checks with uniform messages: "<name> = <value> is out of range [lo, hi] (unit)".
/// The one place a range is written is the options struct's validate(), which uses these.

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

/// "<value> is out of range [lo, hi] (unit)" or "<value> is not a finite number; allowed ...".
std::string out_of_range_detail(double value, const Interval& range, std::string_view unit);

/// "<name> = " + out_of_range_detail(...).
std::string out_of_range_message(std::string_view name, double value, const Interval& range,
                                 std::string_view unit);

/// Throws Error(name, out_of_range_detail(...)) (a hisnet::ValueError: what() is
/// out_of_range_message(...), name() the name) unless value is finite and inside the interval.
template <class Error>
void require_in_interval(std::string_view name, double value, const Interval& range,
                         std::string_view unit) {
  if (!in_interval(value, range)) {
    throw Error(std::string(name), out_of_range_detail(value, range, unit));
  }
}

}  // namespace hisnet::runtime
