#include "network/element.h"

#include <gtest/gtest.h>

#include "network/errors.h"

namespace hisnet {
namespace {

TEST(ElementKind, FirstLetterNamesTheKind) {
  EXPECT_EQ(kind_of_element_name("R"), ElementKind::Resistance);
  EXPECT_EQ(kind_of_element_name("Ra"), ElementKind::Resistance);
  EXPECT_EQ(kind_of_element_name("I2"), ElementKind::Inertance);
  EXPECT_EQ(kind_of_element_name("C_acc"), ElementKind::Compliance);
}

TEST(ElementKind, UnknownLetterIsAnErrorNamingIt) {
  try {
    kind_of_element_name("L1");
    FAIL() << "expected ValueError";
  } catch (const ValueError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown element kind 'L'"), std::string::npos);
  }
}

TEST(NaturalOrder, NumbersCompareByValue) {
  EXPECT_TRUE(natural_less("R2", "R10"));
  EXPECT_FALSE(natural_less("R10", "R2"));
  EXPECT_TRUE(natural_less("C_A", "C_B"));
  EXPECT_FALSE(natural_less("R1", "R1"));
}

}  // namespace
}  // namespace hisnet
