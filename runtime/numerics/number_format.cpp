#include "runtime/numerics/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace hisnet::runtime {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  int precision = 1;
  for (; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  // Positional notation up to 1e5 ("100", "25000"); %g would write "1e+02".
  const int exponent10 =
      value == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(value))));
  if (exponent10 >= precision && exponent10 <= 5) {
    std::snprintf(buffer, sizeof buffer, "%.*g", exponent10 + 1, value);
  }
  // Compact the exponent: "1e+08" -> "1e8", "3.7e-05" -> "3.7e-5".
  std::string text(buffer);
  const auto e = text.find('e');
  if (e == std::string::npos) return text;
  std::string mantissa = text.substr(0, e);
  std::string exponent = text.substr(e + 1);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  const auto first_digit = exponent.find_first_not_of('0');
  exponent = first_digit == std::string::npos ? "0" : exponent.substr(first_digit);
  return mantissa + "e" + sign + exponent;
}

}  // namespace hisnet::runtime
