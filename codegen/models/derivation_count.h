#pragma once
/// \file
/// How many symbolic (GiNaC) derivations of a model this process has run: each branch operator
/// of a network or netlist and each half-car host counts one. A model served by the built-ins or
/// by the on-disk cache by structure costs none; tests read the counter to prove it.

#include <cstdint>

namespace hisnet::codegen {

/// Derivations so far in this process (thread-safe).
std::uint64_t symbolic_derivations() noexcept;

/// Called by each derivation (derive_branch, derive_netlist_branch, host_functions).
void count_symbolic_derivation() noexcept;

}  // namespace hisnet::codegen
