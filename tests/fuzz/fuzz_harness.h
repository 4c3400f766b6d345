#pragma once
/// \file
/// What every fuzzing harness of tests/fuzz/ shares: libFuzzer's entry point (defined once per
/// harness, called by libFuzzer or by replay_main.cpp) and the harness's oracle.
///
/// A harness feeds its bytes to one parser of user input. The parser may accept them or reject
/// them with a hisnet::UserError (the documented way to say "bad input"); anything else is a
/// finding: a crash or sanitizer report, a hang, a std:: or nlohmann exception that escapes
/// (the program would report it as an internal error), or a property of an accepted input
/// that does not hold (fuzz_require), such as the canonical text not parsing back to the same
/// value.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace hisnet::fuzz {

/// Aborts (a finding libFuzzer records with its input) when `ok` is false.
inline void fuzz_require(bool ok, const char* property) {
  if (ok) return;
  std::fprintf(stderr, "fuzz: property violated: %s\n", property);
  std::abort();
}

/// The harness input as text.
inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace hisnet::fuzz
