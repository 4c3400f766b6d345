#pragma once
/// \file
/// `hisnet ss`: the state-space model x' = A x + B u, y = C x + D u + D1 u' of one network's
/// half-car at given values (NetworkModel::state_space), with its poles and stability.

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// `hisnet ss --network EXPR|FILE.net [--set NAME=VALUE,...] [--vehicle FILE] [--json]`: state,
/// input and output names, A, B, C, D, D1, the poles (natural frequency, damping ratio) and
/// whether the model is asymptotically stable.
void add_ss_command(CLI::App& app);

}  // namespace hisnet::cli
