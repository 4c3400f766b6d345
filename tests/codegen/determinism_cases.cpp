#include "tests/codegen/determinism_cases.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

#include "codegen/emitter.h"
#include "codegen/ir_builder.h"

namespace hisnet::codegen::testing {

std::string determinism_source(const SymbolCreation& creation) {
  std::vector<GiNaC::symbol> unrelated;
  for (int i = 0; i < creation.extra_symbols; ++i) {
    unrelated.emplace_back("unrelated" + std::to_string(i));
  }
  std::vector<std::string> names = {"C_A", "I_r", "R_a", "R_l", "R_u", "c_t", "k_L",
                                    "k_R", "k_t", "l_L", "l_R", "m_s", "s"};
  std::map<std::string, GiNaC::symbol> table;
  std::vector<std::string> creation_order = names;
  if (creation.reverse) std::reverse(creation_order.begin(), creation_order.end());
  for (const std::string& n : creation_order) table.emplace(n, GiNaC::symbol(n));
  auto sym = [&](const char* n) { return table.at(n); };
  const GiNaC::symbol s = sym("s");
  std::vector<GiNaC::symbol> inputs;
  std::vector<std::string> input_names;
  for (const std::string& n : names) {
    if (n == "s") continue;
    inputs.push_back(table.at(n));
    input_names.push_back(n);
  }

  // A half-car-like dynamic stiffness matrix; its determinant and a minor times a valve factor
  // are polynomials in s. (No normal(): its sign choice is a symbolic/ concern, not codegen's.)
  const GiNaC::ex kt = sym("k_t") + sym("c_t") * s;
  GiNaC::matrix m(3, 3);
  m(0, 0) = sym("m_s") * s * s + (sym("R_u") + sym("R_l")) * s + sym("k_L") + sym("k_R");
  m(0, 1) = m(1, 0) = sym("k_L") * sym("l_L") - sym("k_R") * sym("l_R");
  m(1, 1) = sym("I_r") * s * s + sym("k_L") * pow(sym("l_L"), 2) + sym("k_R") * pow(sym("l_R"), 2);
  m(0, 2) = m(2, 0) = -sym("k_L");
  m(1, 2) = m(2, 1) = -sym("k_L") * sym("l_L");
  m(2, 2) = kt + sym("k_L") + sym("R_a") * s;
  const GiNaC::ex numerator = m.determinant();
  const GiNaC::ex denominator =
      (1 + sym("C_A") * sym("R_u") * s) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1));
  const std::vector<GiNaC::ex> polynomials = {numerator, denominator};

  const PolynomialCoefficients plain = lower_polynomial_coefficients(inputs, polynomials, s);
  const PolynomialCoefficients horner =
      lower_polynomial_coefficients(inputs, polynomials, s, LowerOptions{.horner = true});
  auto coefficient_names = [](const PolynomialCoefficients& pc) {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < pc.degrees.size(); ++k) {
      for (int j = 0; j <= pc.degrees[k]; ++j) {
        out.push_back((k == 0 ? "num_s" : "den_s") + std::to_string(j));
      }
    }
    return out;
  };

  // Transcendental outputs and a seeded random polynomial over the names.
  std::mt19937 rng(42);
  GiNaC::ex random_poly = 0;
  for (int t = 0; t < 60; ++t) {
    GiNaC::ex term =
        GiNaC::numeric(static_cast<int>(rng() % 19) - 9, 1 + static_cast<int>(rng() % 4));
    for (int d = static_cast<int>(rng() % 5); d > 0; --d) term *= inputs[rng() % inputs.size()];
    random_poly += term;
  }
  const GiNaC::ex moment = sym("k_L") * sym("l_L") - sym("k_R") * sym("l_R");
  const std::vector<GiNaC::ex> misc = {
      sqrt(sym("k_L") / sym("m_s")) * exp(-sym("R_a") * sym("C_A")) + log(sym("I_r")),
      random_poly.expand(),
      moment / (sym("k_L") + sym("k_R")) - pow(moment, 2) / (sym("I_r") + 1),
  };

  EmitOptions options;
  options.spec_path = "specs/tests/determinism.net";
  options.spec_text = "determinism cases\n";
  options.cpp_namespace = "hisnet::generated::determinism";
  options.symbol_prefix = "hisnet_det_";
  std::vector<EvaluatorFunction> functions = {
      {"coefficients", plain.program, input_names, coefficient_names(plain)},
      {"coefficients_horner", horner.program, input_names, coefficient_names(horner)},
      {"misc", lower(inputs, misc), input_names, {"transcendental", "random_poly", "rational"}},
  };
  // Jacobians: GiNaC's derivatives (whose term order depends on the serials too), of the
  // Horner-lowered coefficients with respect to every input and of `misc` with respect to some.
  std::vector<GiNaC::ex> coefficients;
  for (const GiNaC::ex& p : polynomials) {
    const GiNaC::ex e = p.expand();
    for (int j = 0; j <= e.degree(s); ++j) coefficients.push_back(e.coeff(s, j));
  }
  std::vector<int> all;
  for (std::size_t j = 0; j < inputs.size(); ++j) all.push_back(static_cast<int>(j));
  functions[1].jacobian = JacobianFunction{
      lower_jacobian(inputs, coefficients, all, LowerOptions{.horner = true}), all};
  const std::vector<int> some = {0, 6, 10, 2};
  functions[2].jacobian = JacobianFunction{lower_jacobian(inputs, misc, some), some};
  return emit_source(options, functions);
}

}  // namespace hisnet::codegen::testing
