#pragma once
/// \file
/// Lets gtest print SpNetworks as their canonical text in failure messages.

#include <ostream>

#include "network/sp_network.h"

namespace hisnet {
inline void PrintTo(const SpNetwork& n, std::ostream* os) { *os << n.to_string(); }
}  // namespace hisnet
