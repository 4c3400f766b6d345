#pragma once
/// \file
/// `hisnet realise CANDIDATE [--values R=...,I=...,C=...,C_A=...] [--out DIR] [--budget N]
/// [--json]`: the physical-realisation stage (study/physical_study.h) for one network. The
/// flags map to a RealiseRequest (realise_request.h), validated before any long work; the
/// stage itself, shared with `hisnet design --physical`, is in cli/physical_stage.h.

#include <CLI/CLI.hpp>

namespace hisnet::cli {

void add_realise_command(CLI::App& app);

}  // namespace hisnet::cli
