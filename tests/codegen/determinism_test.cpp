#include <gtest/gtest.h>

#include "runtime/jit/process.h"
#include "tests/codegen/determinism_cases.h"

namespace hisnet::codegen::testing {
namespace {

::testing::AssertionResult byte_identical(const std::string& a, const std::string& b) {
  if (a == b) return ::testing::AssertionSuccess();
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const std::size_t line_start = a.rfind('\n', i) == std::string::npos ? 0 : a.rfind('\n', i) + 1;
  return ::testing::AssertionFailure()
         << "outputs differ at byte " << i << " (sizes " << a.size() << " and " << b.size()
         << "), line starting: " << a.substr(line_start, 120);
}

TEST(Determinism, ReverseSymbolCreationGivesByteIdenticalSource) {
  const std::string forward = determinism_source({false, 0});
  const std::string reverse = determinism_source({true, 0});
  EXPECT_TRUE(byte_identical(forward, reverse));
  EXPECT_GT(forward.size(), 1000u);
}

TEST(Determinism, ShiftedSerialsGiveByteIdenticalSource) {
  EXPECT_TRUE(byte_identical(determinism_source({false, 0}), determinism_source({true, 137})));
}

TEST(Determinism, SeparateProcessesGiveByteIdenticalSource) {
  // Separate processes also get different heap addresses, which GiNaC's hashing may depend on.
  const auto forward = runtime::jit::run_process({HISNET_DETERMINISM_PROBE, "forward", "0"}, 120);
  const auto reverse = runtime::jit::run_process({HISNET_DETERMINISM_PROBE, "reverse", "59"}, 120);
  ASSERT_TRUE(forward.succeeded()) << forward.output;
  ASSERT_TRUE(reverse.succeeded()) << reverse.output;
  EXPECT_TRUE(byte_identical(forward.output, reverse.output));
  EXPECT_TRUE(byte_identical(forward.output, determinism_source({false, 0})));
}

}  // namespace
}  // namespace hisnet::codegen::testing
