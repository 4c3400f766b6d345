// The fully expanded half-car closed form (CoefficientForm::Expanded, via the sparse ring or its
// GiNaC fallback) equals the shared form (docs/MODEL.md §2–§3): den and all 27 numerators.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "network/sp_network.h"
#include "symbolic/half_car.h"
#include "symbolic/sp_impedance.h"
#include "symbolic/sparse_ring.h"

namespace hisnet::symbolic {
namespace {

// Expands a shared-form coefficient, a DAG of sums and products, in GiNaC, each distinct
// sub-expression once: GiNaC's expand() re-expands a shared sub-expression at every occurrence,
// which for the half car takes many times longer.
class MemoisedExpand {
 public:
  GiNaC::ex operator()(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) return e;
    const auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    GiNaC::ex r;
    if (GiNaC::is_exactly_a<GiNaC::add>(e)) {
      GiNaC::exvector terms;
      for (size_t k = 0; k < e.nops(); ++k) terms.push_back((*this)(e.op(k)));
      r = GiNaC::ex(GiNaC::add(terms)).expand();
    } else if (GiNaC::is_exactly_a<GiNaC::mul>(e)) {
      r = 1;
      for (size_t k = 0; k < e.nops(); ++k) r = (r * (*this)(e.op(k))).expand();
    } else if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
      r = GiNaC::pow((*this)(e.op(0)), e.op(1)).expand();
    } else {
      r = e.expand();
    }
    memo_.emplace(e, r);
    return r;
  }

 private:
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> memo_;
};

void expect_equal(const HalfCarTransferFunctions& expanded, const HalfCarTransferFunctions& shared,
                  const std::string& label) {
  MemoisedExpand expand;
  auto check = [&](const PolynomialInS& e, const PolynomialInS& s, const std::string& what) {
    const int d = std::max(e.degree(), s.degree());
    for (int k = 0; k <= d; ++k) {
      EXPECT_TRUE((e.coefficient(k) - expand(s.coefficient(k))).expand().is_zero())
          << label << ": " << what << ", coefficient of s^" << k;
    }
  };
  check(expanded.den, shared.den, "den");
  ASSERT_EQ(expanded.num.size(), 9u);
  ASSERT_EQ(shared.num.size(), 9u);
  for (size_t o = 0; o < 9; ++o) {
    ASSERT_EQ(expanded.num[o].size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
      check(expanded.num[o][i], shared.num[o][i],
            half_car_outputs()[o] + "/" + half_car_inputs()[i]);
    }
  }
}

struct Case {
  const char* name;
  const char* network;  // empty: the benchmark branch
};

// The benchmark network N17 (the largest: about 79 000 terms over den and the 27 numerators) and
// smaller candidates; each
// comparison costs a GiNaC expansion of the shared form, so the list is kept short.
class ExpandedEqualsShared : public ::testing::TestWithParam<Case> {};

TEST_P(ExpandedEqualsShared, DenominatorAndEveryNumerator) {
  const Case& c = GetParam();
  SymbolTable t;
  const BranchOperator g = *c.network
                               ? candidate_branch(sp_impedance(parse_sp_network(c.network), t), t)
                               : benchmark_branch(t);
  const auto shared = derive_half_car(t, g, g);
  const auto expanded = derive_half_car(t, g, g, CoefficientForm::Expanded);
  expect_equal(expanded, shared, c.name);
}

INSTANTIATE_TEST_SUITE_P(Networks, ExpandedEqualsShared,
                         ::testing::Values(Case{"benchmark", ""}, Case{"N17", "C | (R + I)"},
                                           Case{"I", "I"}, Case{"R_par_I", "R | I"},
                                           Case{"I_par_C", "I | C"}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::string(p.param.name);
                         });

// A rational coefficient cannot enter the int64 ring: the GiNaC fallback gives the same result.
// Every checked-in candidate's branch operator is representable in the sparse ring, so the
// expanded closed forms take the fast path (a fallback would only show in the timing).
TEST(ExpandedSparsePath, EveryStandardCandidateBranchIsRepresentable) {
  for (const char* expr : {"R", "I", "C", "R + I", "R | I", "R + C", "R | C", "I + C", "I | C",
                           "R + I + C", "R | I | C", "R + (I | C)", "I + (R | C)", "C + (R | I)",
                           "R | (I + C)", "I | (R + C)", "C | (R + I)"}) {
    SymbolTable t;
    const BranchOperator g = candidate_branch(sp_impedance(parse_sp_network(expr), t), t);
    SparseRing ring(t);
    for (const auto* p : {&g.P, &g.Q}) {
      for (const auto& c : p->coefficients()) {
        EXPECT_NO_THROW((void)ring.from_ex(c)) << expr << ": " << c;
      }
    }
  }
}

TEST(ExpandedFallback, RationalCoefficientFallsBackToGinac) {
  SymbolTable t;
  const GiNaC::ex Ra = t.get("R_a"), CA = t.get("C_A");
  const BranchOperator g{PolynomialInS({GiNaC::numeric(1, 2), CA * Ra}),
                         PolynomialInS::constant(CA)};
  const auto shared = derive_half_car(t, g, g);
  const auto expanded = derive_half_car(t, g, g, CoefficientForm::Expanded);
  expect_equal(expanded, shared, "P = {1/2, C_A R_a}");
}

// Coefficients that fit int64 but whose products do not: the overflow is caught and the GiNaC
// fallback (arbitrary precision) gives the same result.
TEST(ExpandedFallback, Int64OverflowFallsBackToGinac) {
  SymbolTable t;
  const GiNaC::ex Ra = t.get("R_a"), CA = t.get("C_A");
  const GiNaC::ex huge = GiNaC::pow(GiNaC::numeric(2), 62);
  const BranchOperator g{PolynomialInS({GiNaC::ex(1), huge * CA * Ra}),
                         PolynomialInS::constant(huge * CA)};
  const auto shared = derive_half_car(t, g, g);
  const auto expanded = derive_half_car(t, g, g, CoefficientForm::Expanded);
  expect_equal(expanded, shared, "coefficients 2^62");
}

}  // namespace
}  // namespace hisnet::symbolic
