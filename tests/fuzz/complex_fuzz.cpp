/// \file
/// Fuzzing harness of the complex number parser of `--eval` (cli::parse_complex). An accepted
/// number is finite and parses back from its shortest round-trip text `re+imj`.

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
  std::complex<double> z;
  try {
    z = hisnet::cli::parse_complex(hisnet::fuzz::as_text(data, size));
  } catch (const hisnet::UserError&) {
    return 0;  // rejected with a message: fine
  }
  fuzz_require(std::isfinite(z.real()) && std::isfinite(z.imag()), "an accepted value is finite");
  const std::string im = number_text(z.imag());
  const std::string text = number_text(z.real()) + (im.front() == '-' ? "" : "+") + im + "j";
  fuzz_require(hisnet::cli::parse_complex(text) == z, "the value parses back from re+imj");
  return 0;
}
