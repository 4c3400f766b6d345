#include "codegen/models/netlist_branch.h"

#include "codegen/ir_builder.h"
#include "codegen/models/derivation_count.h"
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

BranchDerivation derive_netlist_branch(const Netlist& netlist) {
  count_symbolic_derivation();
  BranchDerivation d;
  d.symbols = std::make_shared<symbolic::SymbolTable>();
  d.g = netlist_branch_operator(netlist, *d.symbols);
  d.input_names = netlist.parameter_names();
  d.input_names.push_back("C_A");
  return d;
}

EvaluatorFunction netlist_branch_function(const std::string& name, const Netlist& netlist,
                                          int deg_p, int deg_q) {
  const BranchDerivation d = derive_netlist_branch(netlist);
  if (d.g.P.degree() > deg_p || d.g.Q.degree() > deg_q) {
    throw ValueError("branch netlist " + netlist.source() + " needs a host of degrees " +
                     std::to_string(d.g.P.degree()) + "/" + std::to_string(d.g.Q.degree()) +
                     " (P/Q of G = s Z_N + 1/C_A); this host provides at most " +
                     std::to_string(deg_p) + "/" + std::to_string(deg_q));
  }
  return branch_function(name, d, deg_p, deg_q, JacobianSpec::all(),
                         "branch netlist " + netlist.source());
}

}  // namespace hisnet::codegen
