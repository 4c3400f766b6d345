// hisnet: hydraulic interconnected suspension design by network synthesis.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/bench_command.h"
#include "cli/design_command.h"
#include "cli/enumerate_command.h"
#include "cli/impedance_command.h"
#include "cli/realise_command.h"
#include "cli/simulate_command.h"
#include "cli/ss_command.h"
#include "cli/strict_numbers.h"
#include "cli/tf_command.h"
#include "network/errors.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hisnet: design hydraulic interconnected suspensions by network synthesis\n"
      "Exit status: 0 success; 2 bad input (the message names the option, file or value); 3 "
      "internal error (a bug in hisnet or a failed solver or compiler; please report it); "
      "other non-zero values are command-line syntax errors"};
  app.require_subcommand(1);
  hisnet::cli::add_design_command(app);
  hisnet::cli::add_simulate_command(app);
  hisnet::cli::add_realise_command(app);
  hisnet::cli::add_impedance_command(app);
  hisnet::cli::add_demo_command(app);
  hisnet::cli::add_tf_command(app);
  hisnet::cli::add_ss_command(app);
  hisnet::cli::add_bench_command(app);
  hisnet::cli::add_enumerate_command(app);
  hisnet::cli::harden_numeric_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const hisnet::UserError& e) {
    std::cerr << "hisnet: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // hisnet::InternalError, or an exception no layer expected: both are bugs to report.
    std::cerr << "hisnet: internal error: " << e.what()
              << "\nThis is a bug in hisnet (or a solver or compiler that failed); please report "
                 "it with the command line that caused it.\n";
    return 3;
  }
  return 0;
}
