#include "codegen/ir.h"

#include <gtest/gtest.h>

#include <set>

#include "codegen/errors.h"

namespace hisnet::codegen {
namespace {

TEST(ProgramBuilder, IdenticalOperationsShareOneNode) {
  ProgramBuilder b(2);
  const int x = b.input(0);
  const int y = b.input(1);
  const int first = b.binary(Op::Mul, x, y);
  const int second = b.binary(Op::Mul, x, y);
  EXPECT_EQ(first, second);
  EXPECT_EQ(b.program().nodes.size(), 3u);
}

TEST(ProgramBuilder, KeepsOperandOrderExactlyAsRequested) {
  ProgramBuilder b(2);
  const int x = b.input(0);
  const int y = b.input(1);
  EXPECT_NE(b.binary(Op::Add, y, x), b.binary(Op::Add, x, y));
  EXPECT_NE(b.binary(Op::Sub, x, y), b.binary(Op::Sub, y, x));
  EXPECT_NE(b.binary(Op::Div, x, y), b.binary(Op::Div, y, x));
  const Node& sum = b.program().nodes[b.binary(Op::Add, y, x)];
  EXPECT_EQ(sum.args, (std::vector<int>{y, x}));
}

TEST(ProgramBuilder, ConstantsAreKeyedByBitPattern) {
  ProgramBuilder b(0);
  EXPECT_EQ(b.constant(0.5), b.constant(0.5));
  EXPECT_NE(b.constant(0.0), b.constant(-0.0));
}

TEST(ProgramBuilder, RejectsOperandsThatDoNotExist) {
  ProgramBuilder b(1);
  EXPECT_THROW(b.unary(Op::Neg, 5), CodegenBug);
  EXPECT_THROW(b.input(1), CodegenBug);
  EXPECT_THROW(b.binary(Op::Neg, 0, 0), CodegenBug);
}

TEST(Validate, RejectsForwardReferences) {
  Program p;
  p.num_inputs = 1;
  p.nodes.push_back(Node{Op::Neg, {1}, 0.0, 0});
  p.nodes.push_back(Node{Op::Input, {}, 0.0, 0});
  EXPECT_THROW(validate(p), CodegenBug);
}

TEST(Validate, RejectsWrongArityAndBadInputIndex) {
  Program wrong_arity;
  wrong_arity.num_inputs = 1;
  wrong_arity.nodes.push_back(Node{Op::Input, {}, 0.0, 0});
  wrong_arity.nodes.push_back(Node{Op::Add, {0}, 0.0, 0});
  EXPECT_THROW(validate(wrong_arity), CodegenBug);

  Program bad_input;
  bad_input.num_inputs = 1;
  bad_input.nodes.push_back(Node{Op::Input, {}, 0.0, 3});
  EXPECT_THROW(validate(bad_input), CodegenBug);
}

TEST(Stats, CountsOnlyReachableOperations) {
  ProgramBuilder b(1);
  const int x = b.input(0);
  const int square = b.binary(Op::Mul, x, x);
  b.unary(Op::Sqrt, x);  // dead
  b.add_output(square);
  const ProgramStats s = stats(b.program());
  EXPECT_EQ(s.operations, 1);
  EXPECT_EQ(s.op_counts.count(Op::Sqrt), 0u);
  EXPECT_EQ(s.op_counts.at(Op::Mul), 1);
  EXPECT_EQ(reachable_nodes(b.program()), (std::vector<bool>{true, true, false}));
}

TEST(OpName, EveryOpHasADistinctName) {
  const Op ops[] = {Op::Input, Op::Constant, Op::Add,  Op::Sub, Op::Mul,
                    Op::Div,   Op::Neg,      Op::Sqrt, Op::Exp, Op::Log};
  std::set<std::string_view> names;
  for (Op op : ops) names.insert(op_name(op));
  EXPECT_EQ(names.size(), std::size(ops));
  EXPECT_EQ(arity(Op::Constant), 0);
  EXPECT_EQ(arity(Op::Log), 1);
  EXPECT_EQ(arity(Op::Div), 2);
}

}  // namespace
}  // namespace hisnet::codegen
