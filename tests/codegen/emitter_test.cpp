#include "codegen/emitter.h"

#include <gtest/gtest.h>

#include <locale>

#include "codegen/errors.h"
#include "codegen/ir_builder.h"
#include "codegen/spec_hash.h"

namespace hisnet::codegen {
namespace {

EvaluatorFunction square_function() {
  GiNaC::symbol x("x");
  return {"square", lower({x}, {x * x}), {"x"}, {"x_squared"}};
}

EmitOptions options() {
  EmitOptions o;
  o.spec_path = "specs/square.net";
  o.spec_text = "square x\n";
  o.generator_version = "hisnet-codegen test";
  o.symbol_prefix = "hisnet_sq_";
  return o;
}

TEST(EmitSource, StartsWithTheContractBanner) {
  const std::string src = emit_source(options(), {square_function()});
  const std::string hash = spec_hash("square x\n", "hisnet-codegen test");
  const std::string expected_banner =
      "// GENERATED FILE — DO NOT EDIT.\n"
      "// Spec: specs/square.net\n"
      "// Generator: hisnet-codegen test\n"
      "// Spec hash: " +
      hash +
      "\n"
      "// Regenerate: make regenerate\n";
  EXPECT_EQ(src.substr(0, expected_banner.size()), expected_banner);
}

TEST(EmitSource, SectionsComeInTheFixedOrder) {
  GiNaC::symbol x("x");
  const EvaluatorFunction root{"root", lower({x}, {sqrt(x)}), {"x"}, {"root"}};
  const std::string src = emit_source(options(), {square_function(), root});
  const std::size_t include = src.find("#include <cmath>");
  const std::size_t metadata = src.find("constexpr char kMetadata[]");
  const std::size_t abi = src.find("extern \"C\" int hisnet_sq_abi_version() noexcept");
  const std::size_t entry =
      src.find("extern \"C\" void hisnet_sq_square(const double* in, double* out) noexcept {");
  ASSERT_NE(include, std::string::npos);
  ASSERT_NE(metadata, std::string::npos);
  ASSERT_NE(abi, std::string::npos);
  ASSERT_NE(entry, std::string::npos);
  EXPECT_LT(include, metadata);
  EXPECT_LT(metadata, abi);
  EXPECT_LT(abi, entry);
  EXPECT_NE(src.find("extern \"C\" void hisnet_sq_square"), std::string::npos);
  EXPECT_NE(src.find("// in[0] = x\n// out[0] = x_squared\n"), std::string::npos);
}

TEST(EmitSource, PolynomialEvaluatorsIncludeNothing) {
  EXPECT_EQ(emit_source(options(), {square_function()}).find("#include"), std::string::npos);
}

TEST(EmitSource, LargeBodiesAreSplitIntoNonInlinedParts) {
  GiNaC::symbol x("x"), y("y");
  GiNaC::ex sum = 0;
  for (int i = 1; i <= 40; ++i) sum += i * pow(x, i) * y;
  EmitOptions o = options();
  o.print.max_operations_per_part = 30;
  const std::string src = emit_source(o, {{"big", lower({x, y}, {sum}), {"x", "y"}, {"value"}}});
  EXPECT_NE(src.find("[[gnu::noinline]] void big_part0(const double* in, double* out, double* w) "
                     "noexcept {"),
            std::string::npos);
  EXPECT_NE(src.find("[[gnu::noinline]] void big_part1("), std::string::npos);
  EXPECT_NE(src.find("extern \"C\" void hisnet_sq_big(const double* in, double* out) noexcept {\n"
                     "  double w["),
            std::string::npos);
  EXPECT_NE(src.find("  (void)out;\n"), std::string::npos);  // early parts write no outputs
}

TEST(EmitSource, IsNormalisedTextWithoutHostDetails) {
  const std::string src = emit_source(options(), {square_function()});
  EXPECT_EQ(src.find('\r'), std::string::npos);
  ASSERT_FALSE(src.empty());
  EXPECT_EQ(src.back(), '\n');
  EXPECT_NE(src.substr(src.size() - 2), "\n\n");
  EXPECT_EQ(src.find("/work"), std::string::npos);
  EXPECT_EQ(src.find("/home"), std::string::npos);
  EXPECT_EQ(src.find("/tmp"), std::string::npos);
}

struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(EmitSource, DoesNotDependOnTheGlobalLocale) {
  GiNaC::symbol x("x");
  const EvaluatorFunction f{"poly", lower({x}, {1234567 * x + GiNaC::numeric(1, 4)}), {"x"}, {"y"}};
  const std::string classic = emit_source(options(), {f});
  const std::locale saved =
      std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  const std::string comma = emit_source(options(), {f});
  std::locale::global(saved);
  EXPECT_EQ(comma, classic);
  EXPECT_NE(classic.find("in[0] * 1234567.0 + 0.25"), std::string::npos) << classic;
}

TEST(EmitSource, UnusedInputArrayIsMarkedUsed) {
  EvaluatorFunction constant{"constant", lower({}, {GiNaC::ex(2)}), {}, {"two"}};
  const std::string src = emit_source(options(), {constant});
  EXPECT_NE(src.find("  (void)in;\n  out[0] = 2.0;\n"), std::string::npos) << src;
}

TEST(MetadataJson, DescribesEveryFunctionInOrder) {
  EvaluatorFunction cube{"cube", lower({GiNaC::symbol("x")}, {GiNaC::ex(1)}), {"x"}, {"one"}};
  EXPECT_EQ(
      metadata_json(options(), {square_function(), cube}),
      "{\"abi_version\":1,\"generator_version\":\"hisnet-codegen test\","
      "\"spec_path\":\"specs/square.net\",\"spec_hash\":\"" +
          spec_hash("square x\n", "hisnet-codegen test") +
          "\",\"symbol_prefix\":\"hisnet_sq_\",\"functions\":["
          "{\"name\":\"square\",\"symbol\":\"hisnet_sq_square\",\"num_inputs\":1,"
          "\"num_outputs\":1,\"operations\":1,\"inputs\":[\"x\"],\"outputs\":[\"x_squared\"]},"
          "{\"name\":\"cube\",\"symbol\":\"hisnet_sq_cube\",\"num_inputs\":1,"
          "\"num_outputs\":1,\"operations\":0,\"inputs\":[\"x\"],\"outputs\":[\"one\"]}]}");
}

TEST(MetadataJson, EscapesQuotesInNames) {
  EvaluatorFunction f = square_function();
  f.input_names = {"x \"bore\""};
  EXPECT_NE(metadata_json(options(), {f}).find("\"inputs\":[\"x \\\"bore\\\"\"]"),
            std::string::npos);
  EXPECT_NE(emit_source(options(), {f}).find("\\\"inputs\\\":[\\\"x \\\\\\\"bore\\\\\\\"\\\"]"),
            std::string::npos);
}

TEST(EmitHeader, DeclaresTheEntryPointsAndTheSpecHash) {
  const std::string h = emit_header(options(), {square_function()});
  EXPECT_NE(h.find("#pragma once"), std::string::npos);
  EXPECT_NE(h.find("inline constexpr std::string_view kSpecHash = \"" +
                   spec_hash("square x\n", "hisnet-codegen test") + "\";"),
            std::string::npos);
  EXPECT_NE(h.find("inline constexpr std::array<std::string_view, 1> kInputNames = {\"x\"};"),
            std::string::npos);
  EXPECT_NE(h.find("void hisnet_sq_square(const double* in, double* out) noexcept;"),
            std::string::npos);
}

TEST(EmitFiles, NamesHeaderAndSourceAfterTheStem) {
  const auto files = emit_files("generated", "square", options(), {square_function()});
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].path, "generated/square.h");
  EXPECT_EQ(files[1].path, "generated/square.cpp");
}

TEST(EmitOptionsValidation, RejectsAbsoluteOrEscapingSpecPaths) {
  for (const char* bad :
       {"/abs/spec.net", "../spec.net", "specs/../../x.net", "C:\\spec.net", ""}) {
    EmitOptions o = options();
    o.spec_path = bad;
    EXPECT_THROW(emit_source(o, {square_function()}), CodegenError) << bad;
  }
}

TEST(EmitOptionsValidation, RejectsBadIdentifiersAndMismatchedNames) {
  EmitOptions o = options();
  o.symbol_prefix = "9bad";
  EXPECT_THROW(emit_source(o, {square_function()}), CodegenError);

  EvaluatorFunction f = square_function();
  f.name = "not an identifier";
  EXPECT_THROW(emit_source(options(), {f}), CodegenError);

  f = square_function();
  f.input_names = {};
  EXPECT_THROW(emit_source(options(), {f}), CodegenError);

  f = square_function();
  f.name = "metadata";
  EXPECT_THROW(emit_source(options(), {f}), CodegenError);

  EXPECT_THROW(emit_source(options(), {square_function(), square_function()}), CodegenError);

  o = options();
  o.regenerate_command = "make\nregenerate";
  EXPECT_THROW(emit_source(o, {square_function()}), CodegenError);
}

// x^2 y with its Jacobian with respect to y only.
EvaluatorFunction product_with_jacobian() {
  GiNaC::symbol x("x"), y("y");
  EvaluatorFunction f{"product", lower({x, y}, {x * x * y, x + y}), {"x", "y"}, {"p", "s"}};
  f.jacobian = JacobianFunction{lower_jacobian({x, y}, {x * x * y, x + y}, {1}), {1}};
  return f;
}

TEST(EmitSource, JacobianCompanionFollowsItsFunction) {
  const std::string src = emit_source(options(), {product_with_jacobian(), square_function()});
  EXPECT_NE(src.find("//   hisnet_sq_product_jacobian: 2 inputs, 2 outputs (d of 2 outputs / d 1 "
                     "inputs), 1 operations\n"),
            std::string::npos)
      << src;
  EXPECT_NE(src.find("void hisnet_sq_product_jacobian(const double* in, double* out) noexcept;\n"),
            std::string::npos);
  const std::size_t value = src.find("extern \"C\" void hisnet_sq_product(");
  const std::size_t jacobian = src.find("extern \"C\" void hisnet_sq_product_jacobian(");
  const std::size_t next = src.find("extern \"C\" void hisnet_sq_square(");
  ASSERT_NE(jacobian, std::string::npos);
  EXPECT_LT(value, jacobian);
  EXPECT_LT(jacobian, next);
  EXPECT_NE(src.find("//   j = 0: in[1] = y\n"), std::string::npos) << src;
  // d(x^2 y)/dy = x^2, d(x + y)/dy = 1.
  EXPECT_NE(src.find("  out[0] = in[0] * in[0];\n  out[1] = 1.0;\n}"), std::string::npos) << src;
}

TEST(EmitSource, SparseJacobianIsZeroFilledThenOnlyItsOtherEntriesAssigned) {
  GiNaC::symbol x("x"), y("y");
  EvaluatorFunction f{"f", lower({x, y}, {x * y, y + 3}), {"x", "y"}, {"p", "s"}};
  f.jacobian = JacobianFunction{lower_jacobian({x, y}, {x * y, y + 3}, {0, 1}), {0, 1}};
  const std::string src = emit_source(options(), {f});
  // d(xy)/dx = y, d(xy)/dy = x, d(y + 3)/dx = 0, d(y + 3)/dy = 1.
  EXPECT_NE(src.find("// 1 of the 4 entries are 0 (the fill loop); the others follow.\n"
                     "extern \"C\" void hisnet_sq_f_jacobian(const double* in, double* out) "
                     "noexcept {\n"
                     "  for (int k = 0; k < 4; ++k) out[k] = 0.0;\n"
                     "  out[0] = in[1];\n  out[1] = in[0];\n  out[3] = 1.0;\n}\n"),
            std::string::npos)
      << src;
}

TEST(EmitSource, FunctionsWithoutJacobianAreEmittedAsBefore) {
  EvaluatorFunction with = product_with_jacobian();
  EvaluatorFunction without = with;
  without.jacobian.reset();
  const std::string a = emit_source(options(), {without});
  const std::string b = emit_source(options(), {with});
  EXPECT_EQ(a.find("jacobian"), std::string::npos);
  // The value function's text is unchanged by the companion.
  const std::size_t start = a.find("// in[0] = x");
  EXPECT_NE(b.find(a.substr(start)), std::string::npos);
}

TEST(MetadataJson, DescribesTheJacobian) {
  EXPECT_NE(metadata_json(options(), {product_with_jacobian()})
                .find("\"outputs\":[\"p\",\"s\"],\"jacobian\":{\"symbol\":\"hisnet_sq_product_"
                      "jacobian\",\"num_outputs\":2,\"operations\":1,\"inputs\":[\"y\"]}}"),
            std::string::npos);
}

TEST(EmitHeader, ListsTheJacobianColumns) {
  const std::string h = emit_header(options(), {product_with_jacobian()});
  EXPECT_NE(h.find("inline constexpr std::array<std::string_view, 1> kJacobianInputNames = "
                   "{\"y\"};\ninline constexpr std::array<int, 1> kJacobianInputIndices = {1};"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("void hisnet_sq_product_jacobian(const double* in, double* out) noexcept;"),
            std::string::npos);
}

TEST(EmitOptionsValidation, RejectsMalformedJacobians) {
  EvaluatorFunction f = product_with_jacobian();
  f.jacobian->inputs = {2};  // not an input
  EXPECT_THROW(emit_source(options(), {f}), CodegenError);
  f = product_with_jacobian();
  f.jacobian->inputs = {};
  EXPECT_THROW(emit_source(options(), {f}), CodegenError);
  f = product_with_jacobian();
  f.jacobian->inputs = {0, 1};  // two columns, but the program has one
  EXPECT_THROW(emit_source(options(), {f}), CodegenError);
  f = product_with_jacobian();
  EvaluatorFunction clash = square_function();
  clash.name = "product_jacobian";
  EXPECT_THROW(emit_source(options(), {f, clash}), CodegenError);
}

TEST(EmitSource, ChangingTheGeneratorVersionChangesTheSpecHash) {
  EmitOptions a = options();
  EmitOptions b = options();
  b.generator_version = "hisnet-codegen test 2";
  EXPECT_NE(spec_hash(a.spec_text, a.generator_version),
            spec_hash(b.spec_text, b.generator_version));
}

}  // namespace
}  // namespace hisnet::codegen
