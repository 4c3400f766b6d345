#pragma once
/// \file
/// Every `hisnet` command on one CLI11 application: the program (main.cpp) and the Python
/// module's in-process runs (python/command_runner.cpp) build the same one.

#include <CLI/CLI.hpp>

namespace hisnet::cli {

/// The program's description, with its exit statuses.
extern const char* const kProgramDescription;

/// Adds design, simulate, realise, impedance, demo, tf, ss, bench, enumerate and compile, and
/// hardens their numeric options (strict_numbers.h).
void add_all_commands(CLI::App& app);

}  // namespace hisnet::cli
