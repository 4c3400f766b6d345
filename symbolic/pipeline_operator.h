#pragma once
/// \file
/// The port operator H(s) = s Z(s) of one pipeline in closed form (issue 13; the runtime side is
/// runtime/vehicle/port_operator.h): Z(s) of the pipeline's ports by nodal analysis
/// (symbolic/nodal_analysis.h), then one common denominator for all entries,
///
///     H_ij(s) = num_ij(s) / den(s),
///
/// in lowest terms: den is the least common multiple of the (already coprime) entries'
/// denominators, so no factor divides den and every numerator; the factor s of H = s Z cancels
/// against den when den(0) = 0 (compliances to the reference make Z ~ 1/s at s = 0). The
/// coefficients of s are expanded polynomials in the parameters, scaled canonically like
/// make_rational's: integer coefficients with no common factor and den's first term (in
/// PolynomialForm order) positive, so that equal operators have identical coefficients.

#include <string>
#include <vector>

#include "network/netlist.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/polynomial_in_s.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

struct PipelineOperator {
  std::vector<std::string> ports;  ///< in netlist order
  PolynomialInS den;
  std::vector<std::vector<PolynomialInS>> num;  ///< ports × ports, symmetric
  /// Highest degree in s of any numerator (0 for all-zero numerators).
  int deg_num() const;
  int deg_den() const { return den.degree(); }
};

/// H = s Z over one common denominator from a port impedance matrix whose entries are coprime
/// num/den (nodal_impedance's); `s` is the Laplace variable of its symbol table.
PipelineOperator pipeline_operator(const ImpedanceMatrix& z, const GiNaC::symbol& s);

/// The same from a pipeline netlist: nodal_impedance(pipeline, symbols, options) then the
/// common denominator. Throws nodal_impedance's errors.
PipelineOperator pipeline_operator(const Netlist& pipeline, SymbolTable& symbols,
                                   const NodalOptions& options = {});

}  // namespace hisnet::symbolic
