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

TEST(GeneratorDeterminism, StateSpaceJacobianIsByteIdenticalAcrossRuns) {
  EmitOptions opts;
  opts.spec_path = "specs/test.json";
  opts.spec_text = "{}";
  JacobianSpec wrt;
  wrt.inputs = {"A_g0", "A_g1", "A_g2", "B_g0", "B_g1", "B_g2"};
  auto emit = [&] {
    return emit_source(opts, {state_space_function("mechanical", false, wrt),
                              state_space_function("mechanical_without_inertance", true, wrt)});
  };
  const std::string first = emit();
  std::vector<GiNaC::symbol> noise;
  for (int i = 0; i < 50; ++i) noise.emplace_back("A_g0");
  const std::string second = emit();
  EXPECT_TRUE(first == second);
  EXPECT_NE(first.find("void hisnet_mechanical_jacobian(const double* in, double* out)"),
            std::string::npos);
}

TEST(StateSpaceJacobian, LeavesTheValueEvaluatorUnchangedAndHasTheAskedColumns) {
  JacobianSpec wrt;
  wrt.inputs = {"B_g1", "A_g0"};
  const EvaluatorFunction with = state_space_function("mechanical", false, wrt);
  const EvaluatorFunction without = state_space_function("mechanical", false);
  EXPECT_FALSE(without.jacobian.has_value());
  ASSERT_TRUE(with.jacobian.has_value());
  EXPECT_TRUE(with.program == without.program);
  EXPECT_EQ(with.jacobian->inputs, (std::vector<int>{20, 16}));
  EXPECT_EQ(with.jacobian->program.outputs.size(), 2 * with.program.outputs.size());
  wrt.inputs = {"A_g3"};
  EXPECT_THROW(state_space_function("mechanical", false, wrt), hisnet::ValueError);
  wrt.inputs = {"A_g0", "A_g0"};
  EXPECT_THROW(state_space_function("mechanical", false, wrt), hisnet::ValueError);
}

TEST(BranchEvaluator, HasItsJacobianWithRespectToEveryInputByDefault) {
  const EvaluatorFunction f = branch_function("n", parse_sp_network("R + (I | C)"), 3, 2);
  ASSERT_TRUE(f.jacobian.has_value());
  EXPECT_EQ(f.jacobian->inputs, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(f.jacobian->program.outputs.size(), 7u * 4u);
  EXPECT_FALSE(
      branch_function("n", parse_sp_network("R"), 3, 2, JacobianSpec::none()).jacobian.has_value());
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
