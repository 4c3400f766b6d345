#pragma once
/// \file
/// Runs one `hisnet` command in this process, as the program would run it (cli/commands.h),
/// and returns what it printed on standard output. The Python module's report-shaped calls
/// (enumerate, impedance, design) use it with --json, so that they accept every option of the
/// command and return exactly what the command computes.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hisnet::python {

/// Parses `args` (no program name) with `app` as if they were argv, running its callbacks.
/// An argument with a NUL character is refused (ValueError "<what>: an argument contains a
/// NUL character": C strings would end there and cut it silently); CLI11's errors propagate.
void parse_arguments(CLI::App& app, const std::string& what, const std::vector<std::string>& args);

/// `args` as the program's arguments (without the program name), e.g. {"enumerate",
/// "--elements", "R=1,C=1", "--json"}. Errors are thrown as the C++ exceptions the program
/// would report (UserError, InternalError; CLI11's CLI::ParseError for an unknown option);
/// `--help` returns the help text. Standard output is captured for the call (one call at a
/// time in the process).
std::string run_command(const std::vector<std::string>& args);

}  // namespace hisnet::python
