// Closed forms of hostile networks and values (issue 12): large series-parallel networks stay
// linear in the algebra, nodal analysis refuses networks too large for it, and numeric
// evaluation neither overflows nor underflows in between.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "network/errors.h"
#include "network/netlist.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::symbolic {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(SpImpedanceScale, FifteenThousandElementSeriesIsLinear) {
  std::string text = "R0";
  for (int i = 1; i < 15000; ++i) text += " + R" + std::to_string(i);
  SymbolTable t;
  const auto start = std::chrono::steady_clock::now();
  const RationalFunction z = sp_impedance(parse_sp_network(text), t);
  EXPECT_EQ(z.num.nops(), 15000u);
  EXPECT_EQ(z.den, 1);
  EXPECT_LT(seconds_since(start), 30.0);
}

TEST(SpImpedanceScale, ClosedFormPastTheTermCapIsAClearError) {
  // A series of n compliances: n terms of n - 1 factors in the numerator.
  std::string text = "C0";
  for (int i = 1; i < 1000; ++i) text += " + C" + std::to_string(i);
  SymbolTable t;
  try {
    sp_impedance(parse_sp_network(text), t);
    FAIL() << "a 1000-compliance series (1e6 factors) was composed";
  } catch (const ValueError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 100000 factors"), std::string::npos)
        << e.what();
  }
}

TEST(NodalImpedanceScale, TooManyNodesIsRefusedBeforeTheDeterminant) {
  std::string text;
  const int n = static_cast<int>(kMaxNodalNodes) + 1;
  for (int i = 0; i < n; ++i) {
    const std::string b = i + 1 == n ? "0" : "n" + std::to_string(i + 1);
    text += "R" + std::to_string(i) + " n" + std::to_string(i) + " " + b + "\n";
  }
  const Netlist net = Netlist::parse(text + "port P n0\n", "chain.net");
  SymbolTable t;
  try {
    nodal_impedance(net, t);
    FAIL();
  } catch (const ValueError& e) {
    EXPECT_NE(std::string(e.what()).find("chain.net: the network has 17 nodes"), std::string::npos)
        << e.what();
  }
}

TEST(ExactEvaluation, HugeValuesGiveTheRepresentableExactValue) {
  // R1 | R2 = R1 R2 / (R1 + R2): the product and the sum overflow a double, the value does not.
  SymbolTable t;
  const RationalFunction z = sp_impedance(parse_sp_network("R1 | R2"), t);
  const auto v = evaluate(z, t, {{"R1", 1e308}, {"R2", 1e308}}, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(v.real(), 5e307);
  EXPECT_EQ(v.imag(), 0.0);
}

TEST(ExactEvaluation, TinyValuesDoNotUnderflowInBetween) {
  SymbolTable t;
  const RationalFunction z = sp_impedance(parse_sp_network("R | C"), t);  // R / (C R s + 1)
  const auto v = evaluate(z, t, {{"R", 1e-300}, {"C", 1e-300}}, {1e-300, 0.0});
  EXPECT_DOUBLE_EQ(v.real(), 1e-300);
}

TEST(ExactEvaluation, ResultBeyondTheDoubleRangeNamesTheValues) {
  SymbolTable t;
  const RationalFunction z = sp_impedance(parse_sp_network("R1 + R2"), t);
  try {
    evaluate(z, t, {{"R1", 1.5e308}, {"R2", 1.5e308}}, {0.0, 1.0});
    FAIL();
  } catch (const ValueError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("R1 = 1.5e+308, R2 = 1.5e+308"), std::string::npos) << what;
    EXPECT_NE(what.find("exceeds the largest double"), std::string::npos) << what;
  }
}

TEST(ExactEvaluation, PoleIsStillASingularNetworkError) {
  SymbolTable t;
  const RationalFunction z = sp_impedance(parse_sp_network("C"), t);
  EXPECT_THROW(evaluate(z, t, {{"C", 1.0}}, {0.0, 0.0}), SingularNetworkError);
}

}  // namespace
}  // namespace hisnet::symbolic
