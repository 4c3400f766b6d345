/// \file
/// Fuzzing harness of the netlist parser (Netlist::parse with its validation, the text of a
/// `--network FILE.net`). An accepted netlist's canonical text must parse back to the same
/// canonical text.

#include "network/errors.h"
#include "network/netlist.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = hisnet::fuzz::as_text(data, size);
  std::optional<hisnet::Netlist> parsed;
  try {
    parsed = hisnet::Netlist::parse(text, "fuzz.net");
  } catch (const hisnet::UserError&) {
    return 0;  // rejected with a message: fine
  }
  const std::string canonical = parsed->to_text();
  const hisnet::Netlist again = hisnet::Netlist::parse(canonical, "canonical.net");
  hisnet::fuzz::fuzz_require(again.to_text() == canonical,
                             "the canonical netlist text parses back to itself");
  return 0;
}
