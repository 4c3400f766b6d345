// Equivalence: compiled generated code against exact GiNaC evaluation at seeded random points.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "codegen/emitter.h"
#include "codegen/ir_builder.h"
#include "codegen/spec_hash.h"
#include "codegen/version.h"
#include "runtime/jit/compiled_library.h"
#include "tests/codegen/codegen_test_support.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::codegen {
namespace {

using GiNaC::ex;
using GiNaC::symbol;
using hisnet::testing::seed_note;
using hisnet::testing::test_seed;

constexpr double kRelativeTolerance = 1e-12;
constexpr int kPoints = 100;

std::vector<symbol> make_symbols(int n) {
  std::vector<symbol> out;
  for (int i = 0; i < n; ++i) out.emplace_back("x" + std::to_string(i));
  return out;
}

EmitOptions emit_options(const std::string& prefix) {
  EmitOptions o;
  o.spec_path = "specs/tests/equivalence.net";
  o.spec_text = prefix;
  o.symbol_prefix = prefix;
  o.cpp_namespace = "hisnet::generated::" + prefix.substr(0, prefix.size() - 1);
  return o;
}

std::vector<std::string> names(const std::string& stem, std::size_t n) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(stem + std::to_string(i));
  return out;
}

// Compiles `program` as one evaluator and compares it at kPoints random points with the exact
// value of `exprs`: |generated - exact| <= 1e-12 * max(|exact|, exact value with absolute
// coefficients), the condition-aware form of the relative error for sums with cancellation.
// Also checks that the compiled code agrees bit for bit with the IR interpreter.
void expect_equivalent(const Program& program, const std::vector<ex>& exprs,
                       const std::vector<symbol>& inputs, const std::string& prefix,
                       std::uint64_t seed, int max_operations_per_part = -1) {
  const EvaluatorFunction f{"eval", program, names("in", inputs.size()),
                            names("out", exprs.size())};
  EmitOptions options = emit_options(prefix);
  if (max_operations_per_part >= 0) options.print.max_operations_per_part = max_operations_per_part;
  const std::string source = emit_source(options, {f});
  std::string error;
  auto library = testing::compile_source(source, prefix, &error);
  ASSERT_TRUE(library) << error;
  auto fn = library->function(prefix + "eval");
  ASSERT_TRUE(fn) << fn.message();

  std::vector<ex> magnitudes;
  for (const ex& e : exprs) magnitudes.push_back(testing::absolute_coefficients(e));
  testing::RandomExpressions random(seed ^ 0x5eed, inputs);
  std::vector<double> out(exprs.size());
  for (int point = 0; point < kPoints; ++point) {
    const std::vector<double> in = random.point(0.5, 2.0);
    fn.value()(in.data(), out.data());
    const std::vector<double> interpreted = evaluate(program, in);
    for (std::size_t k = 0; k < exprs.size(); ++k) {
      const double exact = testing::reference_value(exprs[k], inputs, in);
      const double scale = std::max(std::fabs(exact),
                                    std::fabs(testing::reference_value(magnitudes[k], inputs, in)));
      ASSERT_LE(std::fabs(out[k] - exact), kRelativeTolerance * scale)
          << "output " << k << " at point " << point << ": generated " << out[k] << ", exact "
          << exact << seed_note(seed);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k]), std::bit_cast<std::uint64_t>(interpreted[k]))
          << "compiled and interpreted differ: output " << k << " at point " << point
          << seed_note(seed);
    }
  }
}

TEST(Equivalence, RandomRationalExpressionsMatchExactEvaluation) {
  const std::uint64_t seed = test_seed();
  const std::vector<symbol> x = make_symbols(10);
  testing::RandomExpressions random(seed, x);
  std::vector<ex> exprs;
  for (int i = 0; i < 12; ++i) exprs.push_back(random.rational_expression(4, i % 3 == 0));
  expect_equivalent(lower(x, exprs), exprs, x, "hisnet_eqr_", seed);
}

TEST(Equivalence, RandomPolynomialsMatchWithAndWithoutHorner) {
  const std::uint64_t seed = test_seed() + 1;
  const std::vector<symbol> x = make_symbols(10);
  testing::RandomExpressions random(seed, x);
  std::vector<ex> exprs;
  for (int i = 0; i < 6; ++i) exprs.push_back(random.polynomial(150, 7).expand());
  expect_equivalent(lower(x, exprs), exprs, x, "hisnet_eqp_", seed);
  expect_equivalent(lower(x, exprs, LowerOptions{.horner = true}), exprs, x, "hisnet_eqh_", seed);
}

// Dynamic stiffness matrix of a roll-plane half car with HIS-like coupling: its determinant,
// expanded, has hundreds of terms in 14 parameters and s.
struct HalfCarPolynomial {
  std::vector<symbol> parameters;
  symbol s{"s"};
  ex determinant;
};

HalfCarPolynomial half_car_polynomial() {
  HalfCarPolynomial h;
  for (const char* n : {"C_A", "I_r", "R_a", "R_l", "R_u", "c_tL", "c_tR", "k_L", "k_R", "k_tL",
                        "k_tR", "l_L", "l_R", "m_s", "m_uL", "m_uR"}) {
    h.parameters.emplace_back(n);
  }
  auto p = [&](const std::string& n) {
    for (const symbol& x : h.parameters) {
      if (x.get_name() == n) return x;
    }
    throw std::logic_error("no parameter " + n);
  };
  const symbol& s = h.s;
  const ex coupling = p("R_u") * s + 1 / (p("C_A") * s + 1 / p("R_a"));
  GiNaC::matrix m(4, 4);
  m(0, 0) = p("m_s") * s * s + p("k_L") + p("k_R") + p("R_l") * s;
  m(0, 1) = m(1, 0) = p("k_L") * p("l_L") - p("k_R") * p("l_R");
  m(1, 1) = p("I_r") * s * s + p("k_L") * p("l_L") * p("l_L") + p("k_R") * p("l_R") * p("l_R") +
            coupling * s * p("l_L") * p("l_R");
  m(0, 2) = m(2, 0) = -p("k_L");
  m(0, 3) = m(3, 0) = -p("k_R");
  m(1, 2) = m(2, 1) = -p("k_L") * p("l_L");
  m(1, 3) = m(3, 1) = p("k_R") * p("l_R");
  m(2, 2) = p("m_uL") * s * s + p("c_tL") * s + p("k_tL") + p("k_L");
  m(3, 3) = p("m_uR") * s * s + p("c_tR") * s + p("k_tR") + p("k_R");
  m(2, 3) = m(3, 2) = 0;
  // Clear the coupling's denominator so the determinant is a polynomial.
  h.determinant = (m.determinant() * (p("C_A") * p("R_a") * s + 1)).expand();
  h.determinant = GiNaC::collect(GiNaC::normal(h.determinant), s).expand();
  return h;
}

TEST(Equivalence, RealisticExpandedPolynomialMatches) {
  const std::uint64_t seed = test_seed() + 2;
  const HalfCarPolynomial h = half_car_polynomial();
  ASSERT_GE(h.determinant.nops(), 300u) << "expected hundreds of terms";
  std::vector<symbol> inputs = h.parameters;
  inputs.push_back(h.s);
  expect_equivalent(lower(inputs, {h.determinant}), {h.determinant}, inputs, "hisnet_eqd_", seed);
  expect_equivalent(lower(inputs, {h.determinant}, LowerOptions{.horner = true}), {h.determinant},
                    inputs, "hisnet_eqdh_", seed);
}

TEST(Equivalence, CollectedCoefficientsOfSMatch) {
  const std::uint64_t seed = test_seed() + 3;
  const HalfCarPolynomial h = half_car_polynomial();
  const PolynomialCoefficients pc = lower_polynomial_coefficients(
      h.parameters, {h.determinant}, h.s, LowerOptions{.horner = true});
  ASSERT_EQ(pc.degrees.size(), 1u);
  std::vector<ex> coefficients;
  for (int j = 0; j <= pc.degrees[0]; ++j) coefficients.push_back(h.determinant.coeff(h.s, j));
  expect_equivalent(pc.program, coefficients, h.parameters, "hisnet_eqc_", seed);
}

TEST(Equivalence, BodiesSplitIntoManySmallPartsStillMatch) {
  const std::uint64_t seed = test_seed() + 4;
  const HalfCarPolynomial h = half_car_polynomial();
  const PolynomialCoefficients pc = lower_polynomial_coefficients(
      h.parameters, {h.determinant}, h.s, LowerOptions{.horner = true});
  std::vector<ex> coefficients;
  for (int j = 0; j <= pc.degrees[0]; ++j) coefficients.push_back(h.determinant.coeff(h.s, j));
  expect_equivalent(pc.program, coefficients, h.parameters, "hisnet_eqs_", seed, 40);
}

TEST(LoadedEvaluator, ReportsItsMetadataSpecHashAndAbi) {
  EXPECT_EQ(kAbiVersion, runtime::jit::kGeneratedAbiVersion);
  symbol x("x");
  const EvaluatorFunction f{"twice", lower({x}, {2 * x}), {"x"}, {"y"}};
  const EmitOptions options = emit_options("hisnet_meta_");
  std::string error;
  auto library = testing::compile_source(emit_source(options, {f}), "hisnet_meta_", &error);
  ASSERT_TRUE(library) << error;
  EXPECT_EQ(library->metadata(), metadata_json(options, {f}));

  runtime::jit::JitOptions jit = testing::strict_jit_options("hisnet_meta_");
  jit.expected_spec_hash = spec_hash(options.spec_text, options.generator_version);
  EXPECT_TRUE(runtime::jit::compile_and_load(emit_source(options, {f}), jit));
  jit.expected_spec_hash = "fnv1a64:0000000000000000";
  const auto mismatch = runtime::jit::compile_and_load(emit_source(options, {f}), jit);
  EXPECT_EQ(mismatch.status(), runtime::jit::Status::SpecHashMismatch) << mismatch.message();
}

TEST(LoadedEvaluator, SeveralFunctionsInOneFileAreAllCallable) {
  symbol a("a"), b("b");
  const std::vector<EvaluatorFunction> functions = {
      {"sum", lower({a, b}, {a + b}), {"a", "b"}, {"sum"}},
      {"ratio", lower({a, b}, {a / b, b / a}), {"a", "b"}, {"a_over_b", "b_over_a"}},
  };
  std::string error;
  auto library =
      testing::compile_source(emit_source(emit_options("hisnet_two_"), functions), "", &error);
  ASSERT_TRUE(library) << error;
  const double in[2] = {3.0, 4.0};
  double out[2] = {0.0, 0.0};
  library->function("hisnet_two_sum").value()(in, out);
  EXPECT_EQ(out[0], 7.0);
  library->function("hisnet_two_ratio").value()(in, out);
  EXPECT_EQ(out[0], 0.75);
  EXPECT_EQ(out[1], 4.0 / 3.0);
}

}  // namespace
}  // namespace hisnet::codegen
