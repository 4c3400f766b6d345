#pragma once
/// \file
/// `hisnet enumerate`: the candidate catalogue of an element content (enumeration/catalogue.h),
/// with families, each candidate's Z_N(s), optionally its host's Z(s) after placement, bridge
/// networks, or the generic networks instead.

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// `hisnet enumerate --elements SPEC [--exact] [--labelled] [--bridges] [--generic] [--json]
/// [--limit N] [--accumulator] [--host NETLIST --replace E1,E2]`.
void add_enumerate_command(CLI::App& app);

}  // namespace hisnet::cli
