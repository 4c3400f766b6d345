// hisnet::ValueError keeps the value's name and what is wrong with it, so that a caller can
// say it under the name the user gave the value.
#include "network/errors.h"

#include <gtest/gtest.h>

namespace hisnet {
namespace {

TEST(ValueError, ANamedValueReadsNameEqualsDetail) {
  const ValueError e("bump.height", "0.7 is out of range (0, 0.5] (m)");
  EXPECT_STREQ(e.what(), "bump.height = 0.7 is out of range (0, 0.5] (m)");
  EXPECT_EQ(e.name(), "bump.height");
  EXPECT_EQ(e.detail(), "0.7 is out of range (0, 0.5] (m)");
}

TEST(ValueError, NamedPutsTheOptionInFrontOfTheDetail) {
  const ValueError e =
      ValueError("bump.height", "0.7 is out of range (0, 0.5] (m)").named("--bump-height");
  EXPECT_STREQ(e.what(), "--bump-height: 0.7 is out of range (0, 0.5] (m)");
  EXPECT_EQ(e.name(), "--bump-height");
}

TEST(ValueError, APlainMessageHasNoNameAndIsKeptWhenNamed) {
  const ValueError e("bounds of I = [1e6, 1e3] are invalid");
  EXPECT_TRUE(e.name().empty());
  EXPECT_STREQ(e.named("--bound").what(), "bounds of I = [1e6, 1e3] are invalid");
}

TEST(ParseError, IsAUserErrorWithItsLocation) {
  const ParseError e("a.net", 3, 7, "invalid value");
  const UserError& user = e;
  EXPECT_STREQ(user.what(), "a.net:3:7: invalid value");
}

}  // namespace
}  // namespace hisnet
