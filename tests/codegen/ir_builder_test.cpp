#include "codegen/ir_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "codegen/cpp_printer.h"
#include "codegen/errors.h"
#include "codegen/horner.h"

namespace hisnet::codegen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;

// Statements of a lowered program, one per line, without indentation.
std::string lowered(const std::vector<symbol>& inputs, const std::vector<ex>& outputs,
                    const LowerOptions& options = {}) {
  PrintOptions print;
  print.indent = "";
  return print_statements(lower(inputs, outputs, options), print).text();
}

int count(const Program& p, Op op) {
  const ProgramStats s = stats(p);
  auto it = s.op_counts.find(op);
  return it == s.op_counts.end() ? 0 : it->second;
}

// The kind reported by the UnsupportedExpressionError that lowering `e` throws.
std::string unsupported_kind(const std::vector<symbol>& inputs, const std::vector<ex>& outputs) {
  try {
    lower(inputs, outputs);
  } catch (const UnsupportedExpressionError& e) {
    return e.kind() + " | " + e.what();
  }
  return "no error";
}

TEST(Lower, DocumentedExample) {
  symbol x("x"), y("y");
  EXPECT_EQ(lowered({x, y}, {pow(x + y, 2), 3 * x - y}),
            "const double t0 = in[0] + in[1];\n"
            "out[0] = t0 * t0;\n"
            "out[1] = in[0] * 3.0 - in[1];\n");
}

TEST(Lower, InputsAreReadInTheGivenOrder) {
  symbol a("a"), b("b");
  EXPECT_EQ(lowered({b, a}, {a}), "out[0] = in[1];\n");
  EXPECT_EQ(lowered({b, a}, {b}), "out[0] = in[0];\n");
}

TEST(Lower, FactorsAreOrderedByNameAndCoefficientsComeLast) {
  symbol a("a"), b("b"), c("c");
  // Inputs listed in reverse name order: the product is still a * b * c, then the coefficient.
  EXPECT_EQ(lowered({c, b, a}, {5 * c * a * b}), "out[0] = in[2] * in[1] * in[0] * 5.0;\n");
}

TEST(CommonSubexpressions, SharedProductIsComputedOnce) {
  symbol x("x"), y("y"), z("z");
  const Program p = lower({x, y, z}, {x * y * z, x * y + 1, exp(x * y)});
  EXPECT_EQ(count(p, Op::Mul), 2);  // x*y once, then (x*y)*z
  EXPECT_EQ(lowered({x, y, z}, {x * y * z, x * y + 1, exp(x * y)}),
            "const double t0 = in[0] * in[1];\n"
            "out[0] = t0 * in[2];\n"
            "out[1] = t0 + 1.0;\n"
            "out[2] = std::exp(t0);\n");
}

TEST(CommonSubexpressions, ProductsWithDifferentCoefficientsShareTheirMonomial) {
  symbol x("x"), y("y");
  const Program p = lower({x, y}, {3 * x * y, -5 * x * y});
  EXPECT_EQ(count(p, Op::Mul), 3);  // x*y, (x*y)*3, (x*y)*5
  EXPECT_EQ(count(p, Op::Neg), 1);
}

TEST(CommonSubexpressions, RepeatedOutputIsOneNode) {
  symbol x("x");
  const Program p = lower({x}, {sqrt(x) + 1, sqrt(x) + 1});
  EXPECT_EQ(p.outputs[0], p.outputs[1]);
  EXPECT_EQ(count(p, Op::Sqrt), 1);
}

TEST(IntegerPowers, AreRepeatedSquaring) {
  symbol x("x");
  EXPECT_EQ(count(lower({x}, {pow(x, 8)}), Op::Mul), 3);              // x^2, x^4, x^8
  EXPECT_EQ(count(lower({x}, {pow(x, 7)}), Op::Mul), 4);              // x^2, x^3, x^4, x^7
  EXPECT_EQ(count(lower({x}, {pow(x, 2) + pow(x, 4)}), Op::Mul), 2);  // x^2 shared
  EXPECT_EQ(lowered({x}, {pow(x, 5)}),
            "const double t0 = in[0] * in[0];\n"
            "out[0] = in[0] * (t0 * t0);\n");
}

TEST(IntegerPowers, NegativeExponentCostsOneDivision) {
  symbol x("x"), y("y");
  const Program p = lower({x, y}, {pow(x, -3)});
  EXPECT_EQ(count(p, Op::Div), 1);
  EXPECT_EQ(lowered({x, y}, {x * pow(y, -2)}), "out[0] = in[0] / (in[1] * in[1]);\n");
  EXPECT_EQ(lowered({x, y}, {2 / (x * y)}), "out[0] = 2.0 / (in[0] * in[1]);\n");
}

TEST(HalfIntegerPowers, UseSqrt) {
  symbol x("x");
  EXPECT_EQ(lowered({x}, {sqrt(x)}), "out[0] = std::sqrt(in[0]);\n");
  EXPECT_EQ(lowered({x}, {pow(x, numeric(3, 2))}),
            "const double t0 = std::sqrt(in[0]);\n"
            "out[0] = t0 * (t0 * t0);\n");
  EXPECT_EQ(lowered({x}, {pow(x, numeric(-1, 2))}), "out[0] = 1.0 / std::sqrt(in[0]);\n");
}

TEST(Signs, NegativeCoefficientsBecomeSubtractionAndNegation) {
  symbol x("x"), y("y"), z("z");
  EXPECT_EQ(lowered({x, y}, {x - y}), "out[0] = in[0] - in[1];\n");
  EXPECT_EQ(lowered({x}, {-x}), "out[0] = -in[0];\n");
  EXPECT_EQ(lowered({x, y, z}, {-x * y - z}), "out[0] = -(in[2] + in[0] * in[1]);\n");
  EXPECT_EQ(lowered({x, y}, {y - x}), "out[0] = in[1] - in[0];\n");
  EXPECT_EQ(lowered({x, y}, {-x + y - 1}), "out[0] = in[1] - in[0] - 1.0;\n");
  EXPECT_EQ(lowered({x}, {x - 2}), "out[0] = in[0] - 2.0;\n");
  EXPECT_EQ(lowered({x}, {ex(-2)}), "out[0] = -2.0;\n");
}

TEST(Signs, SumsInsideProductsLowerAlikeWhateverSignGinacChose) {
  // GiNaC stores x*(2a - 3b) as -x*(3b - 2a) or x*(2a - 3b) depending on symbol serials.
  auto program = [](bool a_first) {
    symbol* a = nullptr;
    symbol* b = nullptr;
    symbol first(a_first ? "a" : "b"), second(a_first ? "b" : "a");
    a = a_first ? &first : &second;
    b = a_first ? &second : &first;
    symbol x("x");
    return lowered({*a, *b, x},
                   {x * (2 * *a - 3 * *b), pow(2 * *a - 3 * *b, 3), sqrt(3 * *b - 2 * *a)});
  };
  EXPECT_EQ(program(true), program(false));
}

TEST(Numbers, SmallRationalsAreTheCorrectlyRoundedQuotient) {
  symbol x("x");
  const Program p = lower({x}, {numeric(1, 3) * x, numeric(-7, 10)});
  EXPECT_EQ(evaluate(p, {1.0})[0], 1.0 / 3.0);
  EXPECT_EQ(evaluate(p, {1.0})[1], -0.7);
}

TEST(Numbers, HugeRationalsAreRoundedCorrectly) {
  // (10^30 + 1) / (3 * 10^20): numerator beyond 2^53, so CLN does the rounding.
  const numeric huge = (numeric(10).power(30) + 1) / (3 * numeric(10).power(20));
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 60;
  std::ostringstream decimal;
  decimal << GiNaC::ex(huge).evalf();
  GiNaC::Digits = saved;
  const double expected = std::strtod(decimal.str().c_str(), nullptr);  // correctly rounded
  const Program p = lower({}, {huge});
  EXPECT_EQ(evaluate(p, {})[0], expected);
}

TEST(Numbers, ConstantsAreEvaluated) {
  const Program p = lower({}, {GiNaC::Pi});
  EXPECT_EQ(evaluate(p, {})[0], std::numbers::pi);
}

TEST(Numbers, OutOfRangeNumbersAreRejected) {
  EXPECT_NE(unsupported_kind({}, {GiNaC::pow(numeric(10), 400)}).find("outside the double range"),
            std::string::npos);
  EXPECT_NE(unsupported_kind({}, {GiNaC::pow(numeric(10), -400)}).find("underflows"),
            std::string::npos);
}

TEST(UnsupportedExpressions, NameTheNodeKindAndTheOutput) {
  symbol x("x"), y("y");
  const std::string tan_error = unsupported_kind({x}, {x, tan(x)});
  EXPECT_EQ(tan_error.rfind("function tan |", 0), 0u) << tan_error;
  EXPECT_NE(tan_error.find("output 1"), std::string::npos) << tan_error;
  EXPECT_NE(tan_error.find("got tan(x)"), std::string::npos) << tan_error;

  EXPECT_EQ(unsupported_kind({x}, {pow(x, numeric(1, 3))}).rfind("power with exponent 1/3", 0), 0u);
  EXPECT_EQ(unsupported_kind({x, y}, {pow(x, y)}).rfind("power with a symbolic exponent", 0), 0u);
  EXPECT_EQ(unsupported_kind({x}, {GiNaC::I * x}).rfind("complex number", 0), 0u);
  const std::string missing = unsupported_kind({x}, {x + y});
  EXPECT_EQ(missing.rfind("symbol |", 0), 0u) << missing;
  EXPECT_NE(missing.find("'y' is not an input"), std::string::npos) << missing;
  EXPECT_EQ(unsupported_kind({x}, {GiNaC::lst{x}}).rfind("expression of class lst", 0), 0u);
}

TEST(Lower, RejectsDuplicateInputs) {
  symbol x("x");
  EXPECT_THROW(lower({x, x}, {x}), CodegenError);
}

TEST(Lower, InterpretedProgramMatchesGinacAtAPoint) {
  symbol a("a"), b("b"), c("c");
  const ex e = pow(a + 2 * b, 3) / (1 + c * c) - log(a) * exp(b) + sqrt(c) / a;
  const Program p = lower({a, b, c}, {e});
  const double value = evaluate(p, {1.5, 0.25, 2.0})[0];
  const ex reference = e.subs(GiNaC::lst{a == numeric(3, 2), b == numeric(1, 4), c == 2}).evalf();
  EXPECT_NEAR(value, GiNaC::ex_to<numeric>(reference).to_double(), 1e-13 * std::fabs(value));
}

TEST(LowerJacobian, IsRowMajorOverOutputsAndTheChosenColumns) {
  symbol a("a"), b("b"), c("c");
  // d/dc and d/da of {a^2 b, b c + 3}: columns in the order asked for.
  const Program p = lower_jacobian({a, b, c}, {a * a * b, b * c + 3}, {2, 0});
  ASSERT_EQ(p.num_inputs, 3);
  EXPECT_EQ(evaluate(p, {2.0, 5.0, 7.0}), (std::vector<double>{0.0, 20.0, 5.0, 0.0}));
  EXPECT_THROW(lower_jacobian({a}, {a}, {1}), CodegenError);
}

TEST(LowerJacobian, EqualsGinacDerivativeAtAPoint) {
  symbol a("a"), b("b"), c("c");
  const ex e = pow(a + 2 * b, 3) / (1 + c * c) - log(a) * exp(b) + sqrt(c) / a;
  const Program p = lower_jacobian({a, b, c}, {e}, {0, 1, 2});
  const std::vector<double> got = evaluate(p, {1.5, 0.25, 2.0});
  const GiNaC::lst point{a == numeric(3, 2), b == numeric(1, 4), c == 2};
  for (int j = 0; j < 3; ++j) {
    const symbol& x = j == 0 ? a : j == 1 ? b : c;
    const double expected = GiNaC::ex_to<numeric>(e.diff(x).subs(point).evalf()).to_double();
    EXPECT_NEAR(got[static_cast<size_t>(j)], expected, 1e-13 * std::fabs(expected)) << j;
  }
}

TEST(PolynomialCoefficients, AreLaidOutByAscendingPowerPerPolynomial) {
  symbol a("a"), b("b"), s("s");
  const PolynomialCoefficients pc =
      lower_polynomial_coefficients({a, b}, {pow(1 + a * s, 2), b + s * s * s}, s);
  EXPECT_EQ(pc.degrees, (std::vector<int>{2, 3}));
  EXPECT_EQ(pc.offsets, (std::vector<int>{0, 3}));
  ASSERT_EQ(pc.program.outputs.size(), 7u);
  EXPECT_EQ(evaluate(pc.program, {3.0, 5.0}),
            (std::vector<double>{1.0, 6.0, 9.0, 5.0, 0.0, 0.0, 1.0}));
}

TEST(PolynomialCoefficients, HornerKeepsTheValues) {
  symbol a("a"), b("b"), s("s");
  const ex p = pow(1 + a * s + b, 3);
  const PolynomialCoefficients plain = lower_polynomial_coefficients({a, b}, {p}, s);
  const PolynomialCoefficients horner =
      lower_polynomial_coefficients({a, b}, {p}, s, LowerOptions{.horner = true});
  EXPECT_EQ(evaluate(plain.program, {2.0, 3.0}), evaluate(horner.program, {2.0, 3.0}));
  EXPECT_LT(stats(horner.program).operations, stats(plain.program).operations);
}

TEST(HornerLowering, NeedsNoMoreOperationsThanLoweringTheGinacHornerForm) {
  // GiNaC pulls a numeric content out of every partial sum of horner()'s result
  // (a*x*(1/3 + x*(1/7 + x/11)) becomes 1/231*a*x*(77 + 3*x*(11 + 7*x))); the direct lowering
  // does not pay multiplications for that.
  symbol a("a"), b("b"), x("x");
  const ex p = (a * x / 3 + a * x * x / 7 + a * pow(x, 3) / 11).expand();
  const Program direct = lower({a, b, x}, {p}, LowerOptions{.horner = true});
  const Program via_ginac = lower({a, b, x}, {horner(p, {a, b, x})});
  EXPECT_LT(stats(direct).operations, stats(via_ginac).operations);
  const std::vector<double> point = {0.3, 1.7, 2.9};
  EXPECT_NEAR(evaluate(direct, point)[0], evaluate(via_ginac, point)[0], 1e-14);
}

TEST(PolynomialCoefficients, RejectNonPolynomials) {
  symbol a("a"), s("s");
  EXPECT_THROW(lower_polynomial_coefficients({a}, {a / s}, s), UnsupportedExpressionError);
  EXPECT_THROW(lower_polynomial_coefficients({a}, {exp(s)}, s), UnsupportedExpressionError);
  EXPECT_THROW(lower_polynomial_coefficients({a, s}, {s}, s), CodegenError);
}

}  // namespace
}  // namespace hisnet::codegen
