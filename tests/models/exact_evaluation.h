#pragma once
/// \file
/// Exact evaluation of GiNaC closed forms at the rational values of doubles, for the
/// generated-versus-symbolic equivalence tests.

#include <ginac/ginac.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace hisnet::testing {

// Exact value of a GiNaC expression DAG at rational points, memoised per shared node (GiNaC's
// subs() walks the tree without sharing, which is exponential for determinant expansions).
class ExactEvaluator {
 public:
  explicit ExactEvaluator(GiNaC::exmap values) : values_(std::move(values)) {}
  GiNaC::numeric operator()(const GiNaC::ex& e) {
    auto it = cache_.find(e);
    if (it != cache_.end()) return it->second;
    GiNaC::numeric r;
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      r = GiNaC::ex_to<GiNaC::numeric>(e);
    } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
      r = GiNaC::ex_to<GiNaC::numeric>(values_.at(e));
    } else if (GiNaC::is_a<GiNaC::add>(e)) {
      r = 0;
      for (size_t i = 0; i < e.nops(); ++i) r += (*this)(e.op(i));
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
      r = 1;
      for (size_t i = 0; i < e.nops(); ++i) r *= (*this)(e.op(i));
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
      r = GiNaC::pow((*this)(e.op(0)), GiNaC::ex_to<GiNaC::numeric>(e.op(1)));
    } else {
      throw std::runtime_error("unexpected node in closed form");
    }
    cache_.emplace(e, r);
    return r;
  }

 private:
  GiNaC::exmap values_;
  std::map<GiNaC::ex, GiNaC::numeric, GiNaC::ex_is_less> cache_;
};

// Exact rational close to x (the double itself: every double is a rational).
inline GiNaC::numeric exact(double x) {
  int e = 0;
  const double m = std::frexp(x, &e);
  const auto mant = static_cast<long long>(std::ldexp(m, 53));
  return GiNaC::numeric(mant) * GiNaC::numeric(2).power(GiNaC::numeric(e - 53));
}

}  // namespace hisnet::testing
