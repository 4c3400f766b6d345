#include "codegen/cpp_printer.h"

#include <gtest/gtest.h>

#include "codegen/errors.h"

namespace hisnet::codegen {
namespace {

PrintOptions plain() {
  PrintOptions o;
  o.indent = "";
  return o;
}

TEST(PrintStatements, KeepsParenthesesThatEncodeEvaluationOrder) {
  ProgramBuilder b(3);
  const int x = b.input(0), y = b.input(1), z = b.input(2);
  b.add_output(b.binary(Op::Sub, x, b.binary(Op::Sub, y, z)));  // x - (y - z)
  b.add_output(b.binary(Op::Sub, b.binary(Op::Sub, x, y), z));  // x - y - z
  b.add_output(b.binary(Op::Div, x, b.binary(Op::Mul, y, z)));  // x / (y * z)
  b.add_output(b.binary(Op::Mul, b.binary(Op::Div, x, y), z));  // x / y * z
  b.add_output(b.binary(Op::Mul, b.binary(Op::Add, x, y), z));  // (x + y) * z
  EXPECT_EQ(print_statements(b.program(), plain()).text(),
            "out[0] = in[0] - (in[1] - in[2]);\n"
            "out[1] = in[0] - in[1] - in[2];\n"
            "out[2] = in[0] / (in[1] * in[2]);\n"
            "out[3] = in[0] / in[1] * in[2];\n"
            "out[4] = (in[0] + in[1]) * in[2];\n");
}

TEST(PrintStatements, NeverPrintsTwoMinusSignsInARow) {
  ProgramBuilder b(1);
  const int x = b.input(0);
  b.add_output(b.unary(Op::Neg, b.unary(Op::Neg, x)));
  b.add_output(b.unary(Op::Neg, b.constant(-2.0)));
  b.add_output(b.binary(Op::Sub, x, b.constant(-2.0)));
  EXPECT_EQ(print_statements(b.program(), plain()).text(),
            "out[0] = -(-in[0]);\n"
            "out[1] = -(-2.0);\n"
            "out[2] = in[0] - -2.0;\n");
}

TEST(PrintStatements, SharedNodesGetOneTemporaryEach) {
  ProgramBuilder b(2);
  const int x = b.input(0);
  const int y = b.input(1);
  const int sum = b.binary(Op::Add, x, y);
  b.add_output(b.binary(Op::Mul, sum, sum));
  b.add_output(sum);
  const PrintedStatements printed = print_statements(b.program(), plain());
  EXPECT_EQ(printed.text(),
            "const double t0 = in[0] + in[1];\n"
            "out[0] = t0 * t0;\n"
            "out[1] = t0;\n");
  EXPECT_EQ(printed.temporaries, 1);
  EXPECT_EQ(printed.statements, 3);
  EXPECT_TRUE(printed.reads_inputs());
}

TEST(PrintStatements, LongChainsAreCutIntoBoundedStatements) {
  ProgramBuilder b(1);
  int acc = b.input(0);
  for (int i = 0; i < 10; ++i) acc = b.binary(Op::Add, acc, b.constant(i + 1.0));
  b.add_output(acc);
  PrintOptions o = plain();
  o.max_inline_operations = 4;
  EXPECT_EQ(print_statements(b.program(), o).text(),
            "const double t0 = in[0] + 1.0 + 2.0 + 3.0 + 4.0;\n"
            "const double t1 = t0 + 5.0 + 6.0 + 7.0 + 8.0;\n"
            "out[0] = t1 + 9.0 + 10.0;\n");
}

TEST(PrintStatements, LongProgramsAreSplitIntoPartsSharingAWorkArray) {
  ProgramBuilder b(2);
  const int x = b.input(0);
  const int y = b.input(1);
  const int shared = b.binary(Op::Mul, x, y);  // used in both parts
  const int local = b.binary(Op::Add, x, y);   // used only where it is defined
  const int first = b.binary(Op::Mul, shared, local);
  const int second = b.binary(Op::Sub, shared, b.unary(Op::Sqrt, first));
  b.add_output(first);
  b.add_output(b.binary(Op::Div, second, shared));
  PrintOptions o = plain();
  o.max_inline_operations = 1;
  o.max_operations_per_part = 3;
  const PrintedStatements printed = print_statements(b.program(), o);
  ASSERT_EQ(printed.parts.size(), 2u);
  EXPECT_EQ(printed.parts[0].text,
            "const double t0 = w[0] = in[0] * in[1];\n"
            "const double t1 = in[0] + in[1];\n"
            "w[1] = t0 * t1;\n");
  EXPECT_EQ(printed.parts[1].text,
            "const double t3 = std::sqrt(w[1]);\n"
            "const double t4 = w[0] - t3;\n"
            "out[0] = w[1];\n"
            "out[1] = t4 / w[0];\n");
  EXPECT_EQ(printed.work_size, 2);
  EXPECT_TRUE(printed.parts[0].reads_inputs);
  EXPECT_FALSE(printed.parts[0].writes_outputs);
  EXPECT_FALSE(printed.parts[1].reads_inputs);
  EXPECT_TRUE(printed.parts[1].writes_outputs);
  EXPECT_TRUE(printed.parts[1].uses_work);
}

TEST(PrintStatements, SmallProgramsStayInOnePartWithoutWorkArray) {
  ProgramBuilder b(1);
  b.add_output(b.unary(Op::Exp, b.input(0)));
  const PrintedStatements printed = print_statements(b.program(), plain());
  EXPECT_EQ(printed.parts.size(), 1u);
  EXPECT_EQ(printed.work_size, 0);
  EXPECT_FALSE(printed.parts[0].uses_work);
}

TEST(PrintStatements, WithoutInliningEveryOperationGetsATemporary) {
  ProgramBuilder b(2);
  const int x = b.input(0);
  const int y = b.input(1);
  b.add_output(b.binary(Op::Mul, b.binary(Op::Add, x, y), y));
  PrintOptions o = plain();
  o.inline_single_use = false;
  EXPECT_EQ(print_statements(b.program(), o).text(),
            "const double t0 = in[0] + in[1];\n"
            "const double t1 = t0 * in[1];\n"
            "out[0] = t1;\n");
}

TEST(PrintStatements, SkipsUnreachableNodesAndReportsUnusedInputs) {
  ProgramBuilder b(1);
  b.unary(Op::Exp, b.input(0));  // dead
  b.add_output(b.constant(2.0));
  const PrintedStatements printed = print_statements(b.program(), plain());
  EXPECT_EQ(printed.text(), "out[0] = 2.0;\n");
  EXPECT_FALSE(printed.reads_inputs());
}

TEST(PrintStatements, HonoursArrayNamesAndIndent) {
  ProgramBuilder b(1);
  b.add_output(b.unary(Op::Sqrt, b.input(0)));
  b.add_output(b.unary(Op::Sqrt, b.input(0)));
  PrintOptions o;
  o.input_array = "p";
  o.output_array = "r";
  o.temp_prefix = "w";
  o.indent = "    ";
  EXPECT_EQ(print_statements(b.program(), o).text(),
            "    const double w0 = std::sqrt(p[0]);\n"
            "    r[0] = w0;\n"
            "    r[1] = w0;\n");
}

TEST(PrintStatements, CanSkipOutputsThatAreThePositiveZero) {
  ProgramBuilder b(1);
  b.add_output(b.constant(0.0));
  b.add_output(b.binary(Op::Mul, b.input(0), b.input(0)));
  b.add_output(b.constant(-0.0));  // not +0.0: assigned
  b.add_output(b.constant(0.0));
  PrintOptions o = plain();
  o.skip_zero_outputs = true;
  EXPECT_EQ(print_statements(b.program(), o).text(), "out[1] = in[0] * in[0];\nout[2] = -0.0;\n");
  EXPECT_EQ(print_statements(b.program(), plain()).statements, 4);
}

TEST(PrintStatements, RejectsInvalidPrograms) {
  Program p;
  p.nodes.push_back(Node{Op::Add, {}, 0.0, 0});
  EXPECT_THROW(print_statements(p), CodegenBug);
}

}  // namespace
}  // namespace hisnet::codegen
