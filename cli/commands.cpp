#include "cli/commands.h"

#include "cli/bench_command.h"
#include "cli/bound_command.h"
#include "cli/compile_command.h"
#include "cli/design_command.h"
#include "cli/enumerate_command.h"
#include "cli/impedance_command.h"
#include "cli/pareto_command.h"
#include "cli/realise_command.h"
#include "cli/simulate_command.h"
#include "cli/full_car_command.h"
#include "cli/ss_command.h"
#include "cli/strict_numbers.h"
#include "cli/tf_command.h"

namespace hisnet::cli {

const char* const kProgramDescription =
    "hisnet: design hydraulic interconnected suspensions by network synthesis\n"
    "Exit status: 0 success; 2 bad input (the message names the option, file or value); 3 "
    "internal error (a bug in hisnet or a failed solver or compiler; please report it); "
    "other non-zero values are command-line syntax errors";

void add_all_commands(CLI::App& app) {
  app.require_subcommand(1);
  add_design_command(app);
  add_pareto_command(app);
  add_bound_command(app);
  add_simulate_command(app);
  add_realise_command(app);
  add_impedance_command(app);
  add_demo_command(app);
  add_tf_command(app);
  add_ss_command(app);
  add_full_car_command(app);
  add_bench_command(app);
  add_enumerate_command(app);
  add_compile_command(app);
  harden_numeric_options(app);
}

}  // namespace hisnet::cli
