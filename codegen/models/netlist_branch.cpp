#include "codegen/models/netlist_branch.h"

#include "codegen/ir_builder.h"
#include "network/errors.h"
#include "symbolic/nodal_analysis.h"

namespace hisnet::codegen {

namespace {

void check_branch_netlist(const Netlist& netlist) {
  const auto& ports = netlist.ports();
  if (ports.size() != 1) {
    std::string names;
    for (const auto& p : ports) names += (names.empty() ? ": " : ", ") + p.name;
    throw TopologyError(
        "a branch network needs exactly one port (its two terminals, e.g. "
        "'port P a' or 'port P a b'); " +
        netlist.source() + " has " + std::to_string(ports.size()) + names);
  }
  for (const auto& e : netlist.elements()) {
    if (e.parameter != "C_A") continue;
    throw ValueError(netlist.source() + ":" + std::to_string(e.line) + ": element " + e.name +
                     " uses the parameter name C_A, which is the accumulator compliance the "
                     "branch is placed in series with (docs/MODEL.md §3.2; the model adds it); "
                     "remove the accumulator from the branch netlist or rename the parameter");
  }
}

}  // namespace

symbolic::RationalFunction netlist_branch_impedance(const Netlist& netlist,
                                                    symbolic::SymbolTable& symbols) {
  check_branch_netlist(netlist);
  // nodal_impedance validates the netlist: an open-circuit port is a SingularNetworkError
  // naming its line, a singular nodal matrix one naming the port.
  return symbolic::nodal_impedance(netlist, symbols).Z[0][0];
}

symbolic::BranchOperator netlist_branch_operator(const Netlist& netlist,
                                                 symbolic::SymbolTable& symbols) {
  return symbolic::candidate_branch(netlist_branch_impedance(netlist, symbols), symbols);
}

EvaluatorFunction netlist_branch_function(const std::string& name, const Netlist& netlist,
                                          int deg_p, int deg_q) {
  symbolic::SymbolTable t;
  const auto g = netlist_branch_operator(netlist, t);
  if (g.P.degree() > deg_p || g.Q.degree() > deg_q) {
    throw ValueError("branch netlist " + netlist.source() + " needs a host of degrees " +
                     std::to_string(g.P.degree()) + "/" + std::to_string(g.Q.degree()) +
                     " (P/Q of G = s Z_N + 1/C_A); this host provides at most " +
                     std::to_string(deg_p) + "/" + std::to_string(deg_q));
  }
  std::vector<std::string> input_names = netlist.parameter_names();
  input_names.push_back("C_A");
  std::vector<GiNaC::symbol> inputs;
  for (const auto& n : input_names) inputs.push_back(t.get(n));
  std::vector<GiNaC::ex> outputs;
  std::vector<std::string> output_names;
  for (int k = 0; k <= deg_p; ++k) {
    outputs.push_back(g.P.coefficient(k));
    output_names.push_back("P" + std::to_string(k));
  }
  for (int k = 0; k <= deg_q; ++k) {
    outputs.push_back(g.Q.coefficient(k));
    output_names.push_back("Q" + std::to_string(k));
  }
  EvaluatorFunction fn{name, lower(inputs, outputs, {.horner = true}), input_names, output_names};
  std::vector<int> columns;
  for (size_t j = 0; j < inputs.size(); ++j) columns.push_back(static_cast<int>(j));
  fn.jacobian =
      JacobianFunction{lower_jacobian(inputs, outputs, columns, {.horner = true}), columns};
  return fn;
}

}  // namespace hisnet::codegen
