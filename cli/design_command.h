#pragma once
/// \file
/// `hisnet design`: the network-level case study (docs/MODEL.md §5, §7). With no arguments: the
/// benchmark, the optimised benchmark and every candidate of R=1,I=1,C=1 (N1..N17), each with
/// its element values and C_A optimised for the bump cost under the fishhook roll constraint.
/// Writes report.json, report.md, runs.jsonl (resumable), CSV time histories and gnuplot plots.
/// This file maps the flags to a DesignRequest (design_request.h), which is validated before
/// any long work and run by run_design_request (design_run.h).

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// `hisnet design [--elements SPEC | --network NET ...] [--host NETLIST --replace E1,E2]
/// [--vehicle FILE] [--set NAME=VALUE,...] [--bound NAME=LO:HI,...] [load-case options]
/// [--cost peak|rms] [search options] [--threads N] [--seed N] [--out DIR] [--only ID,...]
/// [--fresh] [--json] [--no-plots] [--physical [--physical-budget N]]`.
void add_design_command(CLI::App& app);

}  // namespace hisnet::cli
