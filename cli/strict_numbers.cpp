#include "cli/strict_numbers.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "network/errors.h"

namespace hisnet::cli {

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// Only digits, one '.', an exponent and signs: rejects "inf", "nan" and hexadecimal floats,
// which std::from_chars would otherwise read.
bool looks_decimal(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.' && c != 'e' && c != 'E' &&
        c != '-' && c != '+') {
      return false;
    }
  }
  return true;
}

std::string range_text(std::int64_t lo, std::int64_t hi) {
  return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

std::optional<double> parse_decimal(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (!looks_decimal(token)) return std::nullopt;
  double v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  // A denormal has lost digits (and no physical value here is that small).
  if (v != 0.0 && std::abs(v) < std::numeric_limits<double>::min()) return std::nullopt;
  return v;
}

std::optional<std::uint64_t> parse_unsigned(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (!all_digits(token)) return std::nullopt;
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || ptr != token.data() + token.size()) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_signed(std::string_view token) {
  std::string_view digits = token;
  if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) digits.remove_prefix(1);
  if (!all_digits(digits)) return std::nullopt;
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || ptr != token.data() + token.size()) return std::nullopt;
  return v;
}

double require_decimal(std::string_view token, const std::string& what) {
  const auto v = parse_decimal(token);
  if (!v) {
    throw ValueError(what + ": '" + std::string(token) +
                     "' is not a finite decimal number (e.g. 2.5e8)");
  }
  return *v;
}

std::int64_t require_integer(std::string_view token, const std::string& what, std::int64_t lo,
                             std::int64_t hi) {
  const auto v = parse_signed(token);
  if (!v || *v < lo || *v > hi) {
    throw ValueError(what + ": '" + std::string(token) + "' is not an integer in " +
                     range_text(lo, hi));
  }
  return *v;
}

namespace {

CLI::Validator strict_validator(const std::string& type) {
  // An empty description keeps the help text (and docs/CLI.md) as it was.
  if (type == "UINT") {
    return CLI::Validator(
        [](std::string& token) -> std::string {
          if (parse_unsigned(token)) return {};
          return "'" + token + "' is not an unsigned decimal integer in [0, " +
                 std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]";
        },
        "");
  }
  if (type == "INT") {
    return CLI::Validator(
        [](std::string& token) -> std::string {
          constexpr std::int64_t lo = std::numeric_limits<int>::min();
          constexpr std::int64_t hi = std::numeric_limits<int>::max();
          const auto v = parse_signed(token);
          if (v && *v >= lo && *v <= hi) return {};
          return "'" + token + "' is not a decimal integer in " + range_text(lo, hi);
        },
        "");
  }
  return CLI::Validator(
      [](std::string& token) -> std::string {
        if (parse_decimal(token)) return {};
        return "'" + token + "' is not a finite decimal number (e.g. 0.25 or 2.5e8)";
      },
      "");
}

}  // namespace

void harden_numeric_options(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string full = option->get_type_name();  // "INT" or "INT:<validator>"
    const std::string type = full.substr(0, full.find(':'));
    if (type == "UINT" || type == "INT" || type == "FLOAT") option->check(strict_validator(type));
  }
  for (CLI::App* sub : app.get_subcommands({})) harden_numeric_options(*sub);
}

}  // namespace hisnet::cli
