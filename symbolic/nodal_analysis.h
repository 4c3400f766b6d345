#pragma once
/// \file
/// Port impedance matrix Z(s) of a multi-port R/I/C network by nodal analysis (docs/MODEL.md §3).
///
/// Sign convention: the flow of port k enters the network at its first node and leaves at its
/// second (for a cylinder port: positive out of the chamber into the pipeline); its pressure is
/// first node minus second node; P = Z(s) Q. Z is symmetric (reciprocal network).
///
/// Method (fraction-free): the nodal admittance matrix Y(s) (one row per non-reference node;
/// a part of the network without the reference node is referred to its first node) gives
/// Z_ij = b_iᵀ adj(Y) b_j / det Y, with b_k the port's incidence vector. The numerator is the
/// bordered determinant −det[[Y, b_j], [b_iᵀ, 0]]. Determinants use Laplace (minor) expansion;
/// both are multiplied by the product of the element impedances' denominators (R, I s) so that
/// they expand to polynomials, and one normal() per entry makes them coprime.

#include <cstddef>
#include <string>
#include <vector>

#include "network/netlist.h"
#include "symbolic/rational_function.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

struct ImpedanceMatrix {
  std::vector<std::string> ports;       ///< in netlist order
  std::vector<std::string> parameters;  ///< element parameter symbols, canonical order
  std::vector<std::vector<RationalFunction>> Z;
};

struct NodalOptions {
  /// Compute only the upper triangle and mirror it (Z = Zᵀ for R/I/C networks). Tests switch it
  /// off to check reciprocity independently.
  bool use_reciprocity = true;
};

/// Most non-reference nodes nodal_impedance accepts. The Laplace expansion's cost grows
/// exponentially with the node count (docs/BENCHMARKS.md); the case-study host has 8 nodes.
inline constexpr std::size_t kMaxNodalNodes = 16;

/// Z(s) of every port pair. Throws SingularNetworkError naming the port when its impedance does
/// not exist, ValueError for more than kMaxNodalNodes nodes.
ImpedanceMatrix nodal_impedance(const Netlist& netlist, SymbolTable& symbols,
                                const NodalOptions& options = {});

}  // namespace hisnet::symbolic
