#include "runtime/numerics/validation.h"

#include <cmath>
#include <string>

#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {

bool in_interval(double value, const Interval& range) {
  if (!std::isfinite(value)) return false;
  const bool above_lo = range.lo_open ? value > range.lo : value >= range.lo;
  const bool below_hi = range.hi_open ? value < range.hi : value <= range.hi;
  return above_lo && below_hi;
}

std::string out_of_range_detail(double value, const Interval& range, std::string_view unit) {
  const std::string interval = std::string(range.lo_open ? "(" : "[") + format_number(range.lo) +
                               ", " + format_number(range.hi) + (range.hi_open ? ")" : "]");
  const std::string unit_text = unit.empty() ? std::string() : " (" + std::string(unit) + ")";
  if (!std::isfinite(value)) {
    return format_number(value) + " is not a finite number; allowed range " + interval + unit_text;
  }
  return format_number(value) + " is out of range " + interval + unit_text;
}

std::string out_of_range_message(std::string_view name, double value, const Interval& range,
                                 std::string_view unit) {
  return std::string(name) + " = " + out_of_range_detail(value, range, unit);
}

}  // namespace hisnet::runtime
