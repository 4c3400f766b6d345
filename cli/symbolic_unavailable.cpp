// The commands (and the part of `tf`) that need the symbolic layer, in a build without it
// (HISNET_BUILD_SYMBOLIC=OFF): each is listed as usual and fails with a message naming the
// build option, instead of being missing. Linked in place of impedance_command.cpp,
// enumerate_command.cpp, compile_command.cpp, bench_command.cpp and tf_closed_form.cpp
// (cli/CMakeLists.txt).
#include <CLI/CLI.hpp>

#include "cli/bench_command.h"
#include "cli/compile_command.h"
#include "cli/enumerate_command.h"
#include "cli/impedance_command.h"
#include "cli/tf_closed_form.h"
#include "network/errors.h"

namespace hisnet::cli {

namespace {

ValueError no_symbolic_layer(const std::string& what) {
  return ValueError("this build has no symbolic layer (HISNET_BUILD_SYMBOLIC=OFF): " + what +
                    " needs GiNaC; rebuild with -DHISNET_BUILD_SYMBOLIC=ON");
}

void add_unavailable(CLI::App& app, const std::string& name, const std::string& description) {
  CLI::App* cmd = app.add_subcommand(name, description + " (not in this build: no GiNaC)");
  cmd->allow_extras();
  cmd->callback([name] { throw no_symbolic_layer("hisnet " + name); });
}

}  // namespace

void add_impedance_command(CLI::App& app) {
  add_unavailable(app, "impedance", "Print a network's impedance Z(s) in closed form");
}

void add_demo_command(CLI::App& app) {
  add_unavailable(app, "demo", "Print the benchmark pipeline's Z(s)");
}

void add_enumerate_command(CLI::App& app) {
  add_unavailable(app, "enumerate", "List candidate networks with their impedances");
}

void add_compile_command(CLI::App& app) {
  add_unavailable(app, "compile", "Precompile the models of an element content");
}

void add_bench_command(CLI::App& app) {
  add_unavailable(app, "bench", "Measure hisnet's performance figures on this machine");
}

void print_closed_form(const NetworkModelArgument& /*network*/, const std::string& /*output*/,
                       const std::string& /*input*/, int /*out*/, int /*in*/, bool /*json*/) {
  throw no_symbolic_layer(
      "the closed form of a transfer function (hisnet tf without --eval or "
      "--bode)");
}

}  // namespace hisnet::cli
