#pragma once
/// \file
/// Closed-form impedance of two-terminal series-parallel networks (docs/MODEL.md §4):
/// Z_R = R, Z_I = I s, Z_C = 1/(C s); series impedances add, parallel admittances add.

#include "network/element.h"
#include "network/sp_network.h"
#include "symbolic/rational_function.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

/// Z(s) of one element whose value is the symbol `value`.
RationalFunction element_impedance(ElementKind kind, const GiNaC::ex& value, const GiNaC::ex& s);

/// Z(s) of a series-parallel network, each element's value the symbol of its name. The
/// composition is fraction-free; one normal() at the end makes numerator and denominator
/// coprime.
RationalFunction sp_impedance(const SpNetwork& network, SymbolTable& symbols);

}  // namespace hisnet::symbolic
