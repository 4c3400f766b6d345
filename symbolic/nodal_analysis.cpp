#include "symbolic/nodal_analysis.h"

#include <map>

#include "network/errors.h"
#include "network/node_union.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::symbolic {

namespace {

// Row index per node; -1 for a grounded node (the reference, or the first node of a part of
// the network that does not contain the reference).
std::map<std::string, int> number_nodes(const Netlist& net) {
  NodeUnion parts;
  const auto find = [&](const std::string& node) { return parts.find(node); };
  for (const auto& e : net.elements()) parts.join(e.node_a, e.node_b);
  std::map<std::string, bool> part_grounded;
  const std::string ref(kReferenceNode);
  for (const auto& n : net.nodes()) find(n);
  for (const auto& e : net.elements()) {
    if (e.node_a == ref || e.node_b == ref) {
      part_grounded[find(ref)] = true;
      break;
    }
  }
  std::map<std::string, int> index;
  index[ref] = -1;
  int next = 0;
  for (const auto& n : net.nodes()) {  // natural order: deterministic
    const std::string root = find(n);
    if (!part_grounded[root]) {
      part_grounded[root] = true;  // this node becomes the part's local reference
      index[n] = -1;
      continue;
    }
    index[n] = next++;
  }
  return index;
}

}  // namespace

ImpedanceMatrix nodal_impedance(const Netlist& net, SymbolTable& symbols,
                                const NodalOptions& options) {
  net.validate();
  const std::size_t nodes = net.nodes().size();
  if (nodes > kMaxNodalNodes) {
    throw ValueError(net.source() + ": the network has " + std::to_string(nodes) +
                     " nodes; the closed form by nodal analysis is limited to " +
                     std::to_string(kMaxNodalNodes) +
                     " (its Laplace determinant grows exponentially with the node count); write a "
                     "series-parallel network as an expression such as 'R1 + (R2 | C)'");
  }
  const auto index = number_nodes(net);
  int n = 0;
  for (const auto& [node, i] : index) n = std::max(n, i + 1);
  const GiNaC::ex s = symbols.s();

  // Y scaled by D = Π (denominators of element admittances) is assembled as Y; D applied later.
  GiNaC::matrix Y(n + 1, n + 1);  // last row/column reserved for the border
  GiNaC::ex scale = 1;
  for (const auto& e : net.elements()) {
    const RationalFunction z = element_impedance(e.kind, symbols.get(e.parameter), s);
    const GiNaC::ex y = z.den / z.num;  // admittance
    scale *= z.num;
    const int a = index.at(e.node_a), b = index.at(e.node_b);
    if (a >= 0) Y(a, a) += y;
    if (b >= 0) Y(b, b) += y;
    if (a >= 0 && b >= 0) {
      Y(a, b) -= y;
      Y(b, a) -= y;
    }
  }
  GiNaC::matrix core(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) core(i, j) = Y(i, j);
  }
  const GiNaC::ex det = n == 0 ? GiNaC::ex(1) : core.determinant(GiNaC::determinant_algo::laplace);
  const GiNaC::ex den = (det * scale).expand();

  ImpedanceMatrix out;
  out.ports = net.port_names();
  out.parameters = net.parameter_names();
  const auto& ports = net.ports();
  const size_t k = ports.size();
  auto incidence = [&](const NetlistPort& p) {
    std::vector<int> b(n, 0);
    const int a = index.at(p.node_pos), c = index.at(p.node_neg);
    if (a >= 0) b[a] += 1;
    if (c >= 0) b[c] -= 1;
    return b;
  };
  out.Z.assign(k, std::vector<RationalFunction>(k));
  for (size_t i = 0; i < k; ++i) {
    const auto bi = incidence(ports[i]);
    for (size_t j = options.use_reciprocity ? i : 0; j < k; ++j) {
      const auto bj = incidence(ports[j]);
      GiNaC::matrix bordered(n + 1, n + 1);
      for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) bordered(r, c) = core(r, c);
        bordered(r, n) = bj[r];
        bordered(n, r) = bi[r];
      }
      bordered(n, n) = 0;
      const GiNaC::ex num =
          (-bordered.determinant(GiNaC::determinant_algo::laplace) * scale).expand();
      if (den.is_zero()) {
        throw SingularNetworkError(net.source() + ": the nodal matrix is singular; port " +
                                   ports[i].name + " has no impedance");
      }
      out.Z[i][j] = make_rational(num, den);
      if (options.use_reciprocity && j != i) out.Z[j][i] = out.Z[i][j];
    }
  }
  return out;
}

}  // namespace hisnet::symbolic
