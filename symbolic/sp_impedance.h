#pragma once
/// \file
/// Closed-form impedance of two-terminal series-parallel networks (docs/MODEL.md §4):
/// Z_R = R, Z_I = I s, Z_C = 1/(C s); series impedances add, parallel admittances add.

#include <cstddef>

#include "network/element.h"
#include "network/sp_network.h"
#include "symbolic/rational_function.h"
#include "symbolic/symbol_table.h"

namespace hisnet::symbolic {

/// Z(s) of one element whose value is the symbol `value`.
RationalFunction element_impedance(ElementKind kind, const GiNaC::ex& value, const GiNaC::ex& s);

/// Largest numerator or denominator sp_impedance builds, counted as the factors of all its
/// terms (C1*C2*s^2: 3); past it the closed form is refused with a ValueError instead of growing
/// without bound (a series of n compliances has n terms of n - 1 factors; a ladder's term count
/// grows exponentially); networks of a few elements per kind stay orders of magnitude below.
inline constexpr std::size_t kMaxSpImpedanceSize = 100000;

/// Z(s) of a series-parallel network, each element's value the symbol of its name. The
/// composition is fraction-free, O(k log k) in the k operands of a series or parallel group;
/// one gcd at the end makes numerator and denominator coprime. ValueError past
/// kMaxSpImpedanceSize.
RationalFunction sp_impedance(const SpNetwork& network, SymbolTable& symbols);

}  // namespace hisnet::symbolic
