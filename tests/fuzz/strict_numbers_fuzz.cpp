/// \file
/// Fuzzing harness of the strict numeric option parsers (cli/strict_numbers.h: every numeric
/// command-line value, e.g. --seed, --limit, --budget, --bump-speed). An accepted decimal is
/// finite and normal (or zero) and parses back from its shortest round-trip text; an accepted
/// integer parses back from its decimal text; the signed and unsigned readers agree where both
/// accept; require_integer accepts exactly what parse_signed accepts within its range and
/// otherwise throws a UserError.

#include <charconv>
#include <cmath>
#include <limits>

#include "cli/strict_numbers.h"
#include "network/errors.h"
#include "tests/fuzz/fuzz_harness.h"

namespace {

template <class T>
std::string number_text(T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void check_decimal(const std::string& token) {
  using hisnet::fuzz::fuzz_require;
  const auto d = hisnet::cli::parse_decimal(token);
  if (!d) return;
  fuzz_require(std::isfinite(*d), "an accepted decimal is finite");
  fuzz_require(*d == 0 || std::isnormal(*d), "an accepted decimal is not denormal");
  fuzz_require(hisnet::cli::parse_decimal(number_text(*d)) == d,
               "an accepted decimal parses back from its text");
}

void check_integers(const std::string& token) {
  using hisnet::fuzz::fuzz_require;
  const auto u = hisnet::cli::parse_unsigned(token);
  const auto s = hisnet::cli::parse_signed(token);
  if (u) {
    fuzz_require(hisnet::cli::parse_unsigned(number_text(*u)) == u,
                 "an accepted unsigned parses back from its text");
  }
  if (s) {
    fuzz_require(hisnet::cli::parse_signed(number_text(*s)) == s,
                 "an accepted signed parses back from its text");
  }
  if (u && s) fuzz_require(*s >= 0 && static_cast<std::uint64_t>(*s) == *u, "readers agree");
  constexpr std::int64_t lo = -1000, hi = 1000;
  try {
    const std::int64_t v = hisnet::cli::require_integer(token, "--fuzz", lo, hi);
    fuzz_require(s && *s == v && v >= lo && v <= hi, "require_integer returns a value in range");
  } catch (const hisnet::UserError&) {
    fuzz_require(!s || *s < lo || *s > hi, "require_integer rejects only what is out of range");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string token = hisnet::fuzz::as_text(data, size);
  check_decimal(token);
  check_integers(token);
  try {
    (void)hisnet::cli::require_decimal(token, "--fuzz");
  } catch (const hisnet::UserError&) {
    hisnet::fuzz::fuzz_require(!hisnet::cli::parse_decimal(token), "require_decimal agrees");
  }
  return 0;
}
