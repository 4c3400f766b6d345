#pragma once
/// \file
/// `hisnet compile`: precompiles every model a sweep over an element content needs, in a few
/// batch libraries (codegen/models/batch_compile.h), into the JIT cache that `hisnet design`
/// then finds them in (e.g. once on a login node before a cluster job; examples/cluster/).

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// `hisnet compile --elements SPEC [--accumulator] [--per-library N] [--threads N] [--limit N]
/// [--json]`.
void add_compile_command(CLI::App& app);

}  // namespace hisnet::cli
