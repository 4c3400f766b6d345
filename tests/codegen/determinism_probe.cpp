// Prints the emitted source of the determinism cases, so a test can compare the output of
// separate processes. Usage: codegen_determinism_probe [forward|reverse] [extra_symbols]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "tests/codegen/determinism_cases.h"

int main(int argc, char** argv) {
  hisnet::codegen::testing::SymbolCreation creation;
  creation.reverse = argc > 1 && std::strcmp(argv[1], "reverse") == 0;
  creation.extra_symbols = argc > 2 ? std::atoi(argv[2]) : 0;
  try {
    const std::string source = hisnet::codegen::testing::determinism_source(creation);
    std::fwrite(source.data(), 1, source.size(), stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "codegen_determinism_probe: %s\n", e.what());
    return 1;
  }
  return 0;
}
