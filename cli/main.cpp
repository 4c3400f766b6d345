// hisnet: hydraulic interconnected suspension design by network synthesis.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "cli/commands.h"
#include "network/errors.h"
#include "network/printable_text.h"
#include "study/distributed.h"

namespace {

// " (rank N)" under mpirun, so that an error of one rank says which; "" otherwise.
std::string rank_tag() {
  const int n = hisnet::study::distributed::size();
  return n > 1 ? " (rank " + std::to_string(hisnet::study::distributed::rank()) + " of " +
                     std::to_string(n) + ")"
               : "";
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun every rank runs this program with the same command line (study/distributed.h).
  const hisnet::study::distributed::Session mpi(argc, argv);
  CLI::App app{hisnet::cli::kProgramDescription};
  hisnet::cli::add_all_commands(app);
  namespace distributed = hisnet::study::distributed;
  try {
    if (distributed::size() > 1 && !(argc > 1 && std::string(argv[1]) == "design")) {
      throw hisnet::UserError("only `hisnet design` runs across MPI ranks (" +
                              std::to_string(distributed::size()) +
                              " here); run other commands without mpirun");
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    // A value out of range or not a number (the strict validators) is bad input, exit 2, as
    // every other error that names an option; CLI11's own codes stay for syntax errors.
    if (dynamic_cast<const CLI::ValidationError*>(&e) ||
        dynamic_cast<const CLI::ConversionError*>(&e))
      code = 2;
    if (code != 0) hisnet::study::distributed::abort_all(code);
    return code;
  } catch (const hisnet::UserError& e) {
    // Messages quote the user's text: shown with control characters and broken UTF-8 escaped.
    std::cerr << "hisnet" << rank_tag() << ": error: " << hisnet::printable(e.what(), true) << "\n";
    hisnet::study::distributed::abort_all(2);  // no rank is left waiting for this one
    return 2;
  } catch (const std::exception& e) {
    // hisnet::InternalError, or an exception no layer expected: both are bugs to report.
    std::cerr << "hisnet" << rank_tag() << ": internal error: " << e.what()
              << "\nThis is a bug in hisnet (or a solver or compiler that failed); please report "
                 "it with the command line that caused it.\n";
    hisnet::study::distributed::abort_all(3);
    return 3;
  }
  return 0;
}
