#pragma once
/// \file
/// Strict parsing of numbers typed on the command line (issue 12): the whole token must be a
/// plain decimal number (no hexadecimal or octal, no `inf`/`nan`, no trailing text), an
/// unsigned value must not be negative, and a value that does not fit its type is rejected
/// instead of being wrapped or saturated. Every message names the option and the allowed
/// range.
///
/// CLI11 2.1 converts integer options with strtoull/strtoll in base 0, so `--seed -1` becomes
/// 2^64 - 1, `--limit 18446744073709551617` saturates and `--seed 010` is 8;
/// harden_numeric_options() puts a validator on every numeric option that rejects those
/// tokens before CLI11 converts them.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hisnet::cli {

/// A finite decimal number spanning the whole token (an optional leading '+'); nullopt for
/// anything else, including a value that overflows or underflows to zero or a denormal.
std::optional<double> parse_decimal(std::string_view token);

/// A non-negative decimal integer spanning the whole token that fits in 64 bits.
std::optional<std::uint64_t> parse_unsigned(std::string_view token);

/// A decimal integer (optional sign) spanning the whole token that fits in 64 bits.
std::optional<std::int64_t> parse_signed(std::string_view token);

/// Parses `token` with parse_decimal; throws ValueError "<what>: '<token>' is not a finite
/// decimal number" otherwise.
double require_decimal(std::string_view token, const std::string& what);

/// Parses `token` as an integer in [lo, hi]; throws ValueError naming `what`, the token and the
/// range otherwise (also for "2.5" and "-1" when lo >= 0).
std::int64_t require_integer(std::string_view token, const std::string& what, std::int64_t lo,
                             std::int64_t hi);

/// Adds a strict validator to every option of `app` and its subcommands whose type is UINT,
/// INT or FLOAT (CLI11's type names): unsigned options take [0, 2^64 - 1], signed ones
/// [-2^31, 2^31 - 1] (every signed option of hisnet is an int), floating ones a finite
/// decimal. The range of each value is then checked by the layer that owns it.
void harden_numeric_options(CLI::App& app);

}  // namespace hisnet::cli
