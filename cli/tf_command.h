#pragma once
#include <CLI/CLI.hpp>

namespace hisnet::cli {
/// `hisnet tf --network EXPR [--set ...] [--vehicle FILE] [--input z_rR] [--output F_R]
///  [--eval S | --bode FMIN:FMAX:N] [--json]`: a half-car transfer function, closed form or values.
void add_tf_command(CLI::App& app);
}  // namespace hisnet::cli
