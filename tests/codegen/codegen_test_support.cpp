#include "tests/codegen/codegen_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace hisnet::codegen::testing {

GiNaC::numeric exact_rational(double value) {
  if (value == 0.0) return 0;
  int exponent = 0;
  const double fraction = std::frexp(value, &exponent);  // value = fraction * 2^exponent
  const auto mantissa = static_cast<long long>(std::ldexp(fraction, 53));
  exponent -= 53;
  const GiNaC::numeric m(static_cast<long>(mantissa));
  const GiNaC::numeric two(2);
  return exponent >= 0 ? m * two.power(exponent) : m / two.power(-exponent);
}

double reference_value(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& symbols,
                       const std::vector<double>& point) {
  GiNaC::exmap values;
  for (std::size_t i = 0; i < symbols.size(); ++i) values[symbols[i]] = exact_rational(point[i]);
  GiNaC::ex v = e.subs(values);
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_rational()) {
    const long saved = GiNaC::Digits;
    GiNaC::Digits = 40;
    v = v.evalf();
    GiNaC::Digits = saved;
  }
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

namespace {
struct AbsoluteCoefficients : GiNaC::map_function {
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(e));
    if (GiNaC::is_a<GiNaC::power>(e)) return GiNaC::pow((*this)(e.op(0)), e.op(1));
    return e.map(*this);
  }
};
}  // namespace

GiNaC::ex absolute_coefficients(const GiNaC::ex& e) {
  AbsoluteCoefficients f;
  return f(e);
}

GiNaC::ex RandomExpressions::coefficient(bool positive) {
  GiNaC::numeric c = GiNaC::numeric(uniform(1, 9)) / uniform(1, 4);
  if (!positive && uniform(0, 1) == 0) c = -c;
  return c;
}

GiNaC::ex RandomExpressions::rational_expression(int depth, bool positive) {
  if (depth <= 0 || uniform(0, 5) == 0) {
    if (uniform(0, 3) == 0) return coefficient(true);
    return symbols_[uniform(0, static_cast<int>(symbols_.size()) - 1)];
  }
  switch (uniform(0, positive ? 4 : 5)) {
    case 0: {  // sum of 2..4 scaled terms
      GiNaC::ex sum = 0;
      for (int i = uniform(2, 4); i > 0; --i) {
        sum += coefficient(positive) * rational_expression(depth - 1, positive);
      }
      return sum;
    }
    case 1:  // product
      return rational_expression(depth - 1, positive) * rational_expression(depth - 1, positive);
    case 2:  // quotient by a positive subexpression plus a positive constant
      return rational_expression(depth - 1, positive) /
             (rational_expression(depth - 1, true) + coefficient(true));
    case 3:  // small positive power
      return GiNaC::pow(rational_expression(depth - 1, positive), uniform(2, 4));
    case 4:  // negative power of a positive subexpression
      return GiNaC::pow(rational_expression(depth - 1, true) + 1, -uniform(1, 3));
    default:  // difference
      return rational_expression(depth - 1, false) - rational_expression(depth - 1, false);
  }
}

GiNaC::ex RandomExpressions::polynomial(int terms, int max_degree, bool positive) {
  GiNaC::ex sum = 0;
  for (int t = 0; t < terms; ++t) {
    GiNaC::ex monomial = coefficient(positive);
    for (int d = uniform(0, max_degree); d > 0; --d) {
      monomial *= symbols_[uniform(0, static_cast<int>(symbols_.size()) - 1)];
    }
    sum += monomial;
  }
  return sum;
}

std::vector<double> RandomExpressions::point(double low, double high) {
  std::uniform_real_distribution<double> d(low, high);
  std::vector<double> p;
  for (std::size_t i = 0; i < symbols_.size(); ++i) p.push_back(d(rng_));
  return p;
}

runtime::jit::JitOptions strict_jit_options(const std::string& symbol_prefix) {
  runtime::jit::JitOptions options;
  const char* cache = std::getenv("HISNET_JIT_CACHE");
  options.cache_dir =
      cache && *cache ? std::string(cache) : ::testing::TempDir() + "hisnet-codegen-tests-jit";
  options.flags = {"-O2",        "-fPIC",    "-shared",
                   "-std=c++17", "-Wall",    "-Wextra",
                   "-Wpedantic", "-Wshadow", "-Wmissing-declarations",
                   "-Werror"};
  options.symbol_prefix = symbol_prefix;
  return options;
}

std::optional<runtime::jit::CompiledLibrary> compile_source(const std::string& source,
                                                            const std::string& symbol_prefix,
                                                            std::string* error) {
  auto result = runtime::jit::compile_and_load(source, strict_jit_options(symbol_prefix));
  if (!result) {
    *error = std::string(runtime::jit::status_name(result.status())) + ": " + result.message();
    return std::nullopt;
  }
  return std::move(result).value();
}

}  // namespace hisnet::codegen::testing
