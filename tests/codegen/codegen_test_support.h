#pragma once
/// \file
/// Helpers shared by the codegen tests: exact reference evaluation with GiNaC, seeded random
/// expressions, and compiling emitted sources through runtime/jit.

#include <ginac/ginac.h>

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "runtime/jit/compiled_library.h"

namespace hisnet::codegen::testing {

/// The exact rational value of a finite double (m * 2^e).
GiNaC::numeric exact_rational(double value);

/// `e` evaluated at `point` (symbol -> double, converted exactly): exact rational arithmetic for
/// rational expressions, else evalf with 40 digits; rounded once to double.
double reference_value(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& symbols,
                       const std::vector<double>& point);

/// `e` with every numeric replaced by its absolute value, which at positive points bounds the
/// magnitude of every partial sum (the condition scale of sums with cancellation).
GiNaC::ex absolute_coefficients(const GiNaC::ex& e);

/// Seeded random expressions over `symbols` built from sums, differences, products, quotients
/// by positive subexpressions and small integer powers; with `positive` only positive
/// coefficients and no differences are used.
class RandomExpressions {
 public:
  RandomExpressions(std::uint64_t seed, std::vector<GiNaC::symbol> symbols)
      : rng_(seed), symbols_(std::move(symbols)) {}
  GiNaC::ex rational_expression(int depth, bool positive = false);
  GiNaC::ex polynomial(int terms, int max_degree, bool positive = false);
  std::vector<double> point(double low, double high);

 private:
  int uniform(int low, int high) { return std::uniform_int_distribution<int>(low, high)(rng_); }
  GiNaC::ex coefficient(bool positive);
  std::mt19937_64 rng_;
  std::vector<GiNaC::symbol> symbols_;
};

/// JIT options of the tests: a cache under the test temp directory (or $HISNET_JIT_CACHE) and
/// the strict warning flags every generated file must pass.
runtime::jit::JitOptions strict_jit_options(const std::string& symbol_prefix = "");

/// Compiles `source` with strict_jit_options(); on failure returns nullopt and sets *error.
std::optional<runtime::jit::CompiledLibrary> compile_source(const std::string& source,
                                                            const std::string& symbol_prefix,
                                                            std::string* error);

}  // namespace hisnet::codegen::testing
