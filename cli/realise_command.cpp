#include "cli/realise_command.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/model_provider.h"
#include "cli/model_settings.h"
#include "cli/network_input.h"
#include "cli/physical_stage.h"
#include "cli/realise_request.h"
#include "cli/report/atomic_file.h"
#include "network/element.h"
#include "network/errors.h"
#include "runtime/models/network_model.h"
#include "study/linear_start.h"
#include "study/physical_study.h"
#include "study/record_checks.h"
#include "support/folder_lock.h"

namespace hisnet::cli {
namespace {

// The flags that are text to be parsed into the request.
struct RealiseFlags {
  std::string values;
  std::string out;
  std::string vehicle;
  std::vector<std::string> set;
  std::string physical;
  bool serial = false;
};

struct RealiseCommand {
  RealiseFlags flags;
  RealiseRequest request;
};

RealiseRequest request_from_flags(const RealiseCommand& c) {
  const RealiseFlags& f = c.flags;
  RealiseRequest r = c.request;
  r.settings = read_model_settings(f.vehicle, f.set);
  r.values = r.settings.element_values;
  if (!f.values.empty()) {
    for (const auto& [k, v] : parse_assignments(f.values, "--values")) {
      if (is_valid_element_name(k)) {
        try {
          check_coupled_value(k, kind_of_element_name(k), v);
        } catch (const ValueError& e) {
          throw e.named("--values " + k);
        }
      }
      if (!r.values.emplace(k, v).second) {
        throw ValueError("--values " + k + ": also given by --set; give each element once");
      }
    }
  }
  if (!f.physical.empty())
    r.params.apply_json(read_json_file(f.physical, "physical parameter"), f.physical);
  r.options.parallel = !f.serial;
  r.out = f.out;
  r.resolve();
  return r;
}

// The linear optimum of the request's network (study/linear_start.h) and its report entry.
nlohmann::json linear_start(RealiseRequest& r) {
  const runtime::NetworkModel model = r.builtin
                                          ? runtime::NetworkModel::find_builtin(r.candidate)
                                          : runtime::model_for_text(model_provider(), r.network);
  std::cerr << "hisnet realise: no --values; optimising the linear network " << r.network
            << " first (" << r.linear_budget << " evaluations)\n";
  const study::LinearStart ls =
      study::optimise_linear_network(model, r.settings.vehicle, r.linear_budget, r.options.seed);
  r.values = ls.values;
  // A design record (study/design_record.h) of the network-level optimum, as report.json's
  // candidates are; its improvement is against the network-level benchmark.
  nlohmann::json j = ls.optimisation;
  j["id"] = "linear_start";
  j["role"] = "linear_start";
  j["network_benchmark_J"] = ls.J_benchmark;
  return j;
}

void print_report(const RealiseRequest& r, const study::PhysicalStageReport& rep) {
  std::cout << "Physical realisation of " << r.network << " (docs/MODEL.md §9)\n" << rep.table();
  if (!rep.realised.adjustments.empty())
    for (const auto& a : rep.realised.adjustments) std::cout << "start: " << a << "\n";
  for (const auto& a : rep.assessment)
    for (const auto& f : a.flags) std::cout << "assessment (" << a.design << "): " << f << "\n";
  std::cout << "time: " << rep.seconds << " s (sizing " << rep.seconds_sizing << ", optimisation "
            << rep.seconds_optimisation << ", assessment " << rep.seconds_assessment << ")\n";
  if (!r.out.empty()) std::cout << "plots and physical.json in " << r.out.string() << "\n";
}

// --out's folder, locked for the whole run as design locks its folder (support/folder_lock.h):
// a second run on it is refused at once instead of sharing physical_runs.jsonl and the plots.
std::optional<support::FolderLock> lock_output_folder(const RealiseRequest& r) {
  if (r.out.empty()) return std::nullopt;
  report::ensure_writable_directory(r.out, "--out");
  std::string busy;
  std::optional<support::FolderLock> lock = support::FolderLock::try_lock(r.out, busy);
  if (!lock) throw UserError("--out " + r.out.string() + ": " + busy);
  return lock;
}

void run_realise(RealiseRequest r) {
  r.validate();  // every option, before any long work
  const std::optional<support::FolderLock> lock = lock_output_folder(r);
  nlohmann::json linear;
  if (r.needs_linear_start()) linear = linear_start(r);
  if (!r.values.count("C_A")) r.values["C_A"] = r.settings.vehicle.C_A;
  std::optional<study::ResultStore> store;  // reruns into the same folder reuse its results
  if (!r.out.empty()) {
    store.emplace(physical_store_path(r.out).string(), study::kPhysicalResultFormat,
                  study::physical_record_problem);
    if (store->skipped_lines() > 0) std::cerr << "note: " << store->rejected_note() << "\n";
  }
  study::PhysicalStageReport rep;
  {
    PhysicalProgressPrinter printer(::isatty(STDERR_FILENO) == 1, r.json);
    rep = study::run_physical_stage(
        r.settings.vehicle, r.params, parse_sp_network(r.network, "CANDIDATE"), r.values, r.options,
        store ? &*store : nullptr, [&](const study::PhysicalProgress& p) { printer.update(p); });
  }
  nlohmann::json j = rep.to_json();
  if (!linear.is_null()) j["linear_start"] = linear;
  if (!r.out.empty()) {
    j["plots"] = plots_json(study::write_stage_plots(rep, r.out));
    report::write_file_atomically(r.out / "physical.json", j.dump(2) + "\n");
  }
  if (r.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  print_report(r, rep);
}

}  // namespace

void add_realise_command(CLI::App& app) {
  auto c = std::make_shared<RealiseCommand>();
  RealiseRequest& r = c->request;
  RealiseFlags& f = c->flags;
  r.options = physical_stage_options(1500, 1);
  CLI::App* cmd = app.add_subcommand(
      "realise",
      "Physical realisation (docs/MODEL.md §9): the physical benchmark, its optimised accumulator "
      "branch, and CANDIDATE built from orifices, pipes and dual-spring devices, optimised on "
      "the nonlinear model");
  cmd->add_option("CANDIDATE", r.candidate,
                  "network at the accumulator inlet: an id N1..N17 or an expression such as "
                  "'C | (R + I)'")
      ->required();
  cmd->add_option("--values", f.values,
                  "linear optimum R=...,I=...,C=...,C_A=... to start from (default: optimise the "
                  "linear network first)");
  cmd->add_option("--out", f.out, "folder for the plots (PNG, SVG, CSV) and physical.json");
  add_field_option(cmd, r.names, "--budget", "budget", r.options.budget,
                   "cost evaluations per physical optimisation");
  add_field_option(cmd, r.names, "--linear-budget", "linear.budget", r.linear_budget,
                   "evaluations of the linear optimisation (without --values)");
  cmd->add_option("--seed", r.options.seed, "seed of the stochastic optimiser stages")
      ->capture_default_str();
  cmd->add_option("--vehicle", f.vehicle, "JSON file overriding vehicle/HIS parameters");
  cmd->add_option("--set", f.set,
                  "values NAME=VALUE,...: vehicle parameters (docs/MODEL.md names), or the "
                  "network's element values and C_A to start from (as --values, which wins)");
  cmd->add_option("--physical", f.physical,
                  "JSON file overriding physical parameters (physical/physical_parameters.h)");
  cmd->add_flag("--serial", f.serial, "run the two optimisations one after the other");
  add_physical_stage_flags(cmd, r.options);
  cmd->add_flag("--json", r.json, "print the report JSON");
  cmd->callback([c]() { run_realise(request_from_flags(*c)); });
}

}  // namespace hisnet::cli
