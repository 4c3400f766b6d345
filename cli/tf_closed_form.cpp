#include "cli/tf_closed_form.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "codegen/models/netlist_branch.h"
#include "network/sp_network.h"
#include "symbolic/half_car.h"
#include "symbolic/polynomial_form.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::cli {

namespace {

// G with each element that takes a vehicle parameter's value written as that parameter.
symbolic::BranchOperator with_vehicle_defaults(const symbolic::BranchOperator& g,
                                               const runtime::NetworkModel& model,
                                               symbolic::SymbolTable& t) {
  GiNaC::exmap substitution;
  for (const auto& [element, vehicle_name] : model.vehicle_defaults()) {
    substitution[t.get(element)] = t.get(vehicle_name);
  }
  if (substitution.empty()) return g;
  auto substituted = [&](const symbolic::PolynomialInS& p) {
    std::vector<GiNaC::ex> c;
    for (const auto& x : p.coefficients()) c.push_back(x.subs(substitution));
    return symbolic::PolynomialInS(std::move(c));
  };
  return {substituted(g.P), substituted(g.Q)};
}

}  // namespace

void print_closed_form(const NetworkModelArgument& network, const std::string& output_name,
                       const std::string& input_name, int out, int in, bool json) {
  const runtime::NetworkModel& model = network.model;
  symbolic::SymbolTable t;
  symbolic::BranchOperator g;
  if (network.netlist) {
    g = codegen::netlist_branch_operator(*network.netlist, t);  // Z_N = Z_11 by nodal analysis
  } else {
    g = symbolic::candidate_branch(symbolic::sp_impedance(parse_sp_network(model.expr()), t), t);
    g = with_vehicle_defaults(g, model, t);
  }
  const auto tf = symbolic::derive_half_car(t, g, g, symbolic::CoefficientForm::Expanded);
  auto collect = [&](const symbolic::PolynomialInS& p) {
    std::vector<std::string> c;
    for (const auto& x : p.coefficients())
      c.push_back(symbolic::PolynomialForm::from_ex(x).to_string());
    return c;
  };
  const auto num = collect(tf.num[static_cast<size_t>(out)][static_cast<size_t>(in)]);
  const auto den = collect(tf.den);
  if (json) {
    nlohmann::ordered_json j{{"network", model.expr()},
                             {"input", input_name},
                             {"output", output_name},
                             {"num", num},
                             {"den", den}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout
      << output_name << "/" << input_name << " of " << model.id() << " (" << model.expr()
      << "), coefficients of s^k, k = 0, 1, ...; host parameters as docs/MODEL.md, A_u and A_l "
         "the chamber areas; the benchmark branch uses R_a and C_A\n";
  for (size_t k = 0; k < num.size(); ++k) std::cout << "num[" << k << "] = " << num[k] << "\n";
  for (size_t k = 0; k < den.size(); ++k) std::cout << "den[" << k << "] = " << den[k] << "\n";
}

}  // namespace hisnet::cli
