#pragma once
/// \file
/// A series-parallel network's impedance as a passive realisation whose storage is |x|^2 / 2
/// (runtime/models/passive_impedance.h; docs/MODEL.md §7.4): the port-Hamiltonian form of the
/// network, built from its tree. Each element has an impedance and an admittance form (R: d;
/// I: l = I, or one state b = c = 1/sqrt(I); C: one state b = c = 1/sqrt(C), or l = C); a series
/// node sums its parts' impedance forms, a parallel node their admittance forms (block-diagonal
/// states: the storage stays the identity), and a form is turned into the other by inverting
/// the port relation with the storage kept (three exact cases: an L term becomes a state, a
/// feedthrough d > 0 is solved for, a strictly proper form's leading 1/(b^T b s) becomes an L
/// term). The result reproduces Z_N(s) exactly and is what the passive bound starts from.

#include <map>
#include <string>

#include "network/sp_network.h"
#include "runtime/models/passive_impedance.h"

namespace hisnet::study {

/// The realisation of `network` with element values (SI) by name. Throws OptionError naming a
/// missing or non-positive, non-finite value.
runtime::PassiveRealisation storage_form(const SpNetwork& network,
                                         const std::map<std::string, double>& values);

/// The same realisation with `extra` decoupled states (b = c = 0) appended: the same Z(s),
/// the state count of a larger family.
runtime::PassiveRealisation padded(const runtime::PassiveRealisation& r, int extra);

}  // namespace hisnet::study
