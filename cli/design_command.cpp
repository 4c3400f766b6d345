#include "cli/design_command.h"

#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cli/design_dry_run.h"
#include "cli/design_flags.h"
#include "cli/design_request.h"
#include "cli/design_run.h"
#include "cli/load_case_flags.h"
#include "cli/model_settings.h"
#include "cli/physical_stage.h"
#include "cli/strict_numbers.h"
#include "network/element.h"
#include "network/errors.h"
#include "runtime/errors.h"
#include "study/distributed.h"

namespace hisnet::cli {

namespace {

void add_output_options(CLI::App* cmd, DesignCommand& c) {
  DesignRequest& r = c.request;
  cmd->add_option("--out", c.flags.out, "output folder")->capture_default_str();
  cmd->add_option("--only", r.only, "optimise only these candidate ids, e.g. N12,N17");
  cmd->add_option("--max-candidates", r.max_candidates,
                  "most candidates one run optimises, [1, 1000000] (R=2,I=2,C=2 has 1923)")
      ->capture_default_str();
  cmd->add_flag("--fresh", r.fresh, "ignore (delete) the results stored in OUT/runs.jsonl");
  cmd->add_flag("--dry-run", r.dry_run,
                "size the study and write nothing: candidates, families, models to compile, and "
                "its CPU time estimated from 3 candidates optimised with these settings");
  cmd->add_flag("--json", r.json, "print report.json on stdout instead of the table");
  cmd->add_option("--mat", r.mat,
                  "also write the ranked table and every design's optimised state space (A, B, C, "
                  "D, D1 and the names; a struct per candidate) to a MAT-file (MATLAB, Octave, "
                  "scipy)")
      ->type_name("FILE");
  cmd->add_flag("--no-plots", c.flags.no_plots,
                "write the CSV and .gp scripts but do not run gnuplot");
  cmd->add_flag("--physical", r.physical.enabled,
                "also realise the best network with physical parts (orifice, pipe, dual-spring "
                "device) in the nonlinear model and re-optimise (report.json gains \"physical\")");
  r.physical.options = physical_stage_options(1500, r.options.seed);
  add_field_option(cmd, r.names, "--physical-budget", "physical.budget", r.physical.options.budget,
                   "cost evaluations per physical optimisation, [10, 1e7]");
  add_physical_stage_flags(cmd, r.physical.options);
}

}  // namespace

void add_design_command(CLI::App& app) {
  auto c = std::make_shared<DesignCommand>();
  CLI::App* cmd = app.add_subcommand(
      "design",
      "Optimise every candidate network at the accumulator inlet (default: the R=1,I=1,C=1 case "
      "study) against the benchmark and the optimised benchmark; writes reports and plots");
  add_candidate_options(cmd, *c);
  add_load_case_options(cmd, c->flags.load, c->request.names);
  add_search_options(cmd, *c);
  add_vehicle_model_options(cmd, *c);
  add_objective_options(cmd, *c);
  add_output_options(cmd, *c);
  cmd->callback([c]() {
    const DesignRequest request = request_from_flags(*c);
    request.validate();  // every option, before any long work
    if (!request.dry_run) return run_design_request(request);
    if (!study::distributed::is_coordinator()) return;  // under mpirun: rank 0 alone
    const DryRunEstimate d = dry_run_design(request);
    std::cout << (request.json ? d.to_json().dump(2) + "\n" : d.to_text()) << std::flush;
  });
}

}  // namespace hisnet::cli
