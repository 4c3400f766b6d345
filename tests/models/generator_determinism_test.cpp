// Regenerating gives byte-identical files, whatever the order in which GiNaC symbols were
// created before (serials differ).
#include <gtest/gtest.h>

#include <ginac/ginac.h>

#include "codegen/models/model_generator.h"
#include "network/errors.h"

namespace hisnet::codegen {
namespace {

GenerationSpec small_spec() {
  GenerationSpec spec;
  spec.path = "specs/test.json";
  spec.text = "{}";
  spec.host_name = "host_test";
  spec.deg_p = 3;
  spec.deg_q = 2;
  spec.candidate_sets.push_back(
      {"t", "R=1,I=1,C=1", {{"N12", "R + (I | C)"}, {"N17", "C | (R + I)"}, {"N5", "R | I"}}});
  return spec;
}

TEST(GeneratorDeterminism, TwoRunsGiveIdenticalBytes) {
  const auto first = generate_all(small_spec());
  std::vector<GiNaC::symbol> noise;
  for (int i = 0; i < 50; ++i) noise.emplace_back("C_A");  // shift serials and hash seeds
  const auto second = generate_all(small_spec());
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].path, second[i].path);
    EXPECT_TRUE(first[i].contents == second[i].contents) << first[i].path << " differs";
  }
}

TEST(GeneratedFiles, CarryBannerHashAndRegenerateCommand) {
  for (const auto& f : generate_all(small_spec())) {
    EXPECT_EQ(f.contents.rfind("// GENERATED FILE — DO NOT EDIT.", 0), 0u) << f.path;
    EXPECT_NE(f.contents.find("Spec hash: fnv1a64:"), std::string::npos) << f.path;
    EXPECT_NE(f.contents.find("Regenerate: make regenerate"), std::string::npos) << f.path;
  }
}

TEST(BranchEvaluator, TooHighDegreeIsAClearError) {
  const SpNetwork big = parse_sp_network("(R1 + I1) | (C1 + R2) | (I2 + C2)");
  EXPECT_THROW(branch_function("big", big, 3, 2), hisnet::ValueError);
}

}  // namespace
}  // namespace hisnet::codegen
