// Test driver: the `realise` subcommand alone, until cli/main.cpp wires it into `hisnet`.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/realise_command.h"

int main(int argc, char** argv) {
  CLI::App app{"hisnet (realise only, test driver)"};
  app.require_subcommand(1);
  hisnet::cli::add_realise_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "hisnet: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
