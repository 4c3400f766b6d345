#pragma once
/// \file
/// `hisnet tf` without --eval/--bode: one transfer function in closed form, every parameter
/// symbolic, numerator and denominator collected in s. Needs the symbolic layer (GiNaC); a
/// build without it (HISNET_BUILD_SYMBOLIC=OFF) throws a ValueError saying so
/// (cli/symbolic_unavailable.cpp).

#include <string>

#include "cli/network_model_argument.h"

namespace hisnet::cli {

/// Prints output/input (indices `out`, `in`) of the network's model as text or, with `json`, as
/// {"network", "input", "output", "num", "den"}. An element whose value defaults to a vehicle
/// parameter (the benchmark's R = R_a, NetworkModel::vehicle_defaults) is written as that
/// parameter.
void print_closed_form(const NetworkModelArgument& network, const std::string& output_name,
                       const std::string& input_name, int out, int in, bool json);

}  // namespace hisnet::cli
