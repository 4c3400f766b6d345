#include "codegen/float_format.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace hisnet::codegen {

std::string format_double(double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(
        "codegen::format_double(): non-finite value has no C++ literal; got " +
        std::string(std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf")));
  }
  // Shortest round-trip form needs at most 24 characters ("-2.2250738585072014e-308").
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) {
    throw std::logic_error("codegen::format_double(): std::to_chars failed (this is a bug)");
  }
  std::string text(buffer.data(), end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

}  // namespace hisnet::codegen
