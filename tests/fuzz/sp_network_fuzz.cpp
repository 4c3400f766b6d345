/// \file
/// Fuzzing harness of the series-parallel expression parser (parse_sp_network, the text of
/// `hisnet impedance|tf|ss|design --network EXPR`). An accepted expression must print in
/// canonical form, parse back to an equal network, and print the same again; its size is its
/// number of element names.

#include "network/errors.h"
#include "network/sp_network.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using hisnet::fuzz::fuzz_require;
  const std::string text = hisnet::fuzz::as_text(data, size);
  std::optional<hisnet::SpNetwork> parsed;
  try {
    parsed = hisnet::parse_sp_network(text);
  } catch (const hisnet::UserError&) {
    return 0;  // rejected with a message: fine
  }
  const std::string canonical = parsed->to_string();
  const hisnet::SpNetwork again = hisnet::parse_sp_network(canonical, "<canonical>");
  fuzz_require(again == *parsed, "the canonical text parses back to an equal network");
  fuzz_require(again.to_string() == canonical, "the canonical text is a fixed point");
  fuzz_require(parsed->size() == static_cast<int>(parsed->element_names().size()),
               "size() counts the element names");
  return 0;
}
