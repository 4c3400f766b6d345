// Golden tests: one per IR op, and one small end-to-end evaluator file.
// Set HISNET_UPDATE_GOLDEN=1 to rewrite tests/codegen/golden/ from the current output.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "codegen/cpp_printer.h"
#include "codegen/emitter.h"
#include "codegen/file_writer.h"
#include "codegen/ir_builder.h"

namespace hisnet::codegen {
namespace {

// Program with one output computing `op` on inputs in[0] (and in[1]).
std::string print_op(Op op) {
  ProgramBuilder b(2);
  int node = 0;
  switch (arity(op)) {
    case 0:
      node = op == Op::Input ? b.input(1) : b.constant(0.25);
      break;
    case 1:
      node = b.unary(op, b.input(0));
      break;
    default: {
      const int lhs = b.input(0);
      const int rhs = b.input(1);
      node = b.binary(op, lhs, rhs);
      break;
    }
  }
  b.add_output(node);
  b.add_output(node);  // a second use forces a temporary for non-atoms
  PrintOptions o;
  o.indent = "";
  return print_statements(b.program(), o).text();
}

TEST(GoldenOp, Input) { EXPECT_EQ(print_op(Op::Input), "out[0] = in[1];\nout[1] = in[1];\n"); }
TEST(GoldenOp, Constant) { EXPECT_EQ(print_op(Op::Constant), "out[0] = 0.25;\nout[1] = 0.25;\n"); }
TEST(GoldenOp, Add) {
  EXPECT_EQ(print_op(Op::Add), "const double t0 = in[0] + in[1];\nout[0] = t0;\nout[1] = t0;\n");
}
TEST(GoldenOp, Sub) {
  EXPECT_EQ(print_op(Op::Sub), "const double t0 = in[0] - in[1];\nout[0] = t0;\nout[1] = t0;\n");
}
TEST(GoldenOp, Mul) {
  EXPECT_EQ(print_op(Op::Mul), "const double t0 = in[0] * in[1];\nout[0] = t0;\nout[1] = t0;\n");
}
TEST(GoldenOp, Div) {
  EXPECT_EQ(print_op(Op::Div), "const double t0 = in[0] / in[1];\nout[0] = t0;\nout[1] = t0;\n");
}
TEST(GoldenOp, Neg) {
  EXPECT_EQ(print_op(Op::Neg), "const double t0 = -in[0];\nout[0] = t0;\nout[1] = t0;\n");
}
TEST(GoldenOp, Sqrt) {
  EXPECT_EQ(print_op(Op::Sqrt),
            "const double t0 = std::sqrt(in[0]);\nout[0] = t0;\nout[1] = t0;\n");
}
TEST(GoldenOp, Exp) {
  EXPECT_EQ(print_op(Op::Exp), "const double t0 = std::exp(in[0]);\nout[0] = t0;\nout[1] = t0;\n");
}
TEST(GoldenOp, Log) {
  EXPECT_EQ(print_op(Op::Log), "const double t0 = std::log(in[0]);\nout[0] = t0;\nout[1] = t0;\n");
}

// A small evaluator: a second-order impedance's numerator and denominator coefficients plus a
// function using sqrt/exp/log, emitted as a complete file.
std::vector<EvaluatorFunction> small_functions() {
  GiNaC::symbol R("R"), L("L"), C("C"), s("s");
  const PolynomialCoefficients pc = lower_polynomial_coefficients(
      {C, L, R}, {1 + R * C * s, R + L * s + R * L * C * pow(s, 2)}, s);
  EvaluatorFunction coefficients{"rlc_coefficients",
                                 pc.program,
                                 {"C", "L", "R"},
                                 {"num_s0", "num_s1", "den_s0", "den_s1", "den_s2"}};
  EvaluatorFunction misc{"misc",
                         lower({C, L, R}, {sqrt(L / C), exp(-R / L) - log(C), 1 / (R * R)}),
                         {"C", "L", "R"},
                         {"characteristic_impedance", "decay", "inverse_square"}};
  return {coefficients, misc};
}

EmitOptions small_options() {
  EmitOptions o;
  o.spec_path = "specs/examples/rlc.net";
  o.spec_text = "R a b\nL b c\nC c 0\n";
  o.generator_version = "hisnet-codegen golden";
  o.cpp_namespace = "hisnet::generated::rlc";
  o.symbol_prefix = "hisnet_rlc_";
  return o;
}

void compare_with_golden(const std::string& name, const std::string& actual) {
  const std::string path = std::string(HISNET_CODEGEN_GOLDEN_DIR) + "/" + name;
  if (const char* update = std::getenv("HISNET_UPDATE_GOLDEN"); update && *update == '1') {
    write_if_changed(path, actual);
    GTEST_SKIP() << "rewrote " << path;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "missing golden file " << path << "; run with HISNET_UPDATE_GOLDEN=1";
  std::ostringstream expected;
  expected << in.rdbuf();
  EXPECT_EQ(actual, expected.str())
      << "generated text differs from " << path
      << "; if the change is intended, rerun with HISNET_UPDATE_GOLDEN=1 and review the diff";
}

TEST(GoldenFile, SmallEvaluatorSource) {
  compare_with_golden("small_evaluator.cpp.golden",
                      emit_source(small_options(), small_functions()));
}

TEST(GoldenFile, SmallEvaluatorHeader) {
  compare_with_golden("small_evaluator.h.golden", emit_header(small_options(), small_functions()));
}

}  // namespace
}  // namespace hisnet::codegen
