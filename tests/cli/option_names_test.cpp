// OptionNames: a core error about an option field is re-thrown under the flag that gave it.
#include "cli/option_names.h"

#include <gtest/gtest.h>

#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::cli {
namespace {

std::string message_of(const OptionNames& names, const std::function<void()>& check,
                       const std::string& prefix = "") {
  try {
    names.check(check, prefix);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

void bad_height() {
  runtime::require_in_interval<runtime::OptionError>("bump.height", 0.7, {0.0, 0.5, true}, "m");
}

TEST(OptionNames, AnErrorAboutAFieldNamesTheOptionThatGaveIt) {
  OptionNames names;
  names.add("bump.height", "--bump-height");
  EXPECT_EQ(message_of(names, bad_height), "--bump-height: 0.7 is out of range (0, 0.5] (m)");
}

TEST(OptionNames, AFieldNoOptionGivesKeepsTheCoreMessage) {
  const OptionNames names;
  EXPECT_EQ(message_of(names, bad_height), "bump.height = 0.7 is out of range (0, 0.5] (m)");
}

TEST(OptionNames, APrefixTellsApartFieldsOfTheSameNameInTwoStructs) {
  OptionNames names;
  names.add("budget", "--budget");
  names.add("physical.budget", "--physical-budget");
  const auto bad_budget = [] {
    runtime::require_in_interval<runtime::OptionError>("budget", 5, {10.0, 1e7}, "evaluations");
  };
  EXPECT_EQ(message_of(names, bad_budget, "physical."),
            "--physical-budget: 5 is out of range [10, 1e7] (evaluations)");
  EXPECT_EQ(message_of(names, bad_budget), "--budget: 5 is out of range [10, 1e7] (evaluations)");
}

TEST(OptionNames, AMessageWithoutAFieldNamePassesUnchangedWithItsType) {
  OptionNames names;
  names.add("bump.height", "--bump-height");
  EXPECT_THROW(names.check([] { throw runtime::ModelError("state space: A is 2x3"); }),
               runtime::ModelError);
  EXPECT_THROW(names.check([] { throw runtime::ParameterError("m_s", "nan is not finite"); }),
               runtime::ParameterError);
}

}  // namespace
}  // namespace hisnet::cli
