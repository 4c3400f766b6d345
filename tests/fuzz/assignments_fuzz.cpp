/// \file
/// Fuzzing harness of the `--set NAME=VALUE,...` parser (cli::parse_assignments). Accepted
/// bindings have non-empty names without ',' or '=', finite values, and parse back to the same
/// map from their shortest round-trip text.

#include <charconv>
#include <cmath>

#include "cli/network_input.h"
#include "network/errors.h"
#include "tests/fuzz/fuzz_harness.h"

namespace {

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using hisnet::fuzz::fuzz_require;
  std::map<std::string, double> parsed;
  try {
    parsed = hisnet::cli::parse_assignments(hisnet::fuzz::as_text(data, size));
  } catch (const hisnet::UserError&) {
    return 0;  // rejected with a message: fine
  }
  std::string joined;
  for (const auto& [name, value] : parsed) {
    fuzz_require(!name.empty(), "a bound name is not empty");
    fuzz_require(name.find_first_of(",=") == std::string::npos, "a name has no ',' or '='");
    fuzz_require(std::isfinite(value), "a bound value is finite");
    joined += (joined.empty() ? "" : ",") + name + "=" + number_text(value);
  }
  fuzz_require(hisnet::cli::parse_assignments(joined) == parsed,
               "the bindings parse back from their text");
  return 0;
}
