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
#include "cli/tf_command.h"
#include "network/errors.h"

int main(int argc, char** argv) {
  CLI::App app{"hisnet: design hydraulic interconnected suspensions by network synthesis"};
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const hisnet::Error& e) {
    std::cerr << "hisnet: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hisnet: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
