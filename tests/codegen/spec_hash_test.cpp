#include "codegen/spec_hash.h"

#include <gtest/gtest.h>

namespace hisnet::codegen {
namespace {

TEST(Fnv1a64, MatchesTheReferenceVectors) {
  // Test vectors from the FNV reference (http://www.isthe.com/chongo/tech/comp/fnv/).
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(SpecHash, HasAFixedFormat) {
  const std::string h = spec_hash("R a b\n", "v1");
  EXPECT_EQ(h.size(), 8u + 16u);
  EXPECT_EQ(h.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef", 8), std::string::npos);
}

TEST(SpecHash, DependsOnSpecAndGeneratorVersion) {
  EXPECT_NE(spec_hash("R a b\n", "v1"), spec_hash("R a c\n", "v1"));
  EXPECT_NE(spec_hash("R a b\n", "v1"), spec_hash("R a b\n", "v2"));
  // The separator keeps ("ab", "c") and ("a", "bc") apart.
  EXPECT_NE(spec_hash("ab", "c"), spec_hash("a", "bc"));
}

TEST(SpecHash, IgnoresLineEndingStyle) {
  EXPECT_EQ(spec_hash("R a b\r\nC b 0\r\n", "v1"), spec_hash("R a b\nC b 0\n", "v1"));
  EXPECT_EQ(canonical_spec_text("a\rb\r\n"), "a\nb\n");
}

}  // namespace
}  // namespace hisnet::codegen
