#include "symbolic/polynomial_form.h"

#include <gtest/gtest.h>

#include "network/errors.h"

namespace hisnet::symbolic {
namespace {

TEST(PolynomialForm, TermsAreOrderedByPowerOfSThenDegreeThenName) {
  GiNaC::symbol s("s"), R("R"), C("C");
  EXPECT_EQ(PolynomialForm::from_ex(1 + R * C * s + C * C * s * s).to_string(),
            "C^2*s^2 + C*R*s + 1");
}

TEST(PolynomialForm, TextDoesNotDependOnSymbolCreationOrder) {
  std::string first, second;
  {
    GiNaC::symbol a("alpha"), b("beta"), c("gamma"), s("s");
    first = PolynomialForm::from_ex(pow(a + b * s - c, 3)).to_string();
  }
  {
    GiNaC::symbol s("s"), c("gamma"), b("beta"), a("alpha");
    second = PolynomialForm::from_ex(pow(a + b * s - c, 3)).to_string();
  }
  EXPECT_EQ(first, second);
}

TEST(PolynomialForm, NonPolynomialIsRejected) {
  GiNaC::symbol x("x");
  EXPECT_THROW(PolynomialForm::from_ex(1 / x), ValueError);
  EXPECT_THROW(PolynomialForm::from_ex(sin(x)), ValueError);
}

TEST(PolynomialForm, RationalCoefficientsAndLatex) {
  GiNaC::symbol C_A("C_A"), s("s");
  const PolynomialForm p = PolynomialForm::from_ex(GiNaC::numeric(3, 8) * C_A * s - 2);
  EXPECT_EQ(p.to_string(), "3/8*C_A*s - 2");
  EXPECT_EQ(p.to_latex(), "\\frac{3}{8} C_{A} s - 2");
}

}  // namespace
}  // namespace hisnet::symbolic
