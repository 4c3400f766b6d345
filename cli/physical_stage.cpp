#include "cli/physical_stage.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>

#include "network/sp_network.h"
#include "study/record_checks.h"

namespace hisnet::cli {

study::PhysicalStageOptions physical_stage_options(int budget, std::uint64_t seed) {
  study::PhysicalStageOptions o;
  o.budget = budget;
  o.seed = seed;
  return o;
}

void add_physical_stage_flags(CLI::App* cmd, study::PhysicalStageOptions& options) {
  physical::LimitPolicy& policy = options.cost.policy;
  cmd->add_option(
         "--coil-diameter", options.rules.coil_diameter,
         "mean coil diameter of a realised inertance (m): a helical channel (docs/MODEL.md "
         "§9.1); 0 for a straight pipe; [0, 2], at least 3 bores (widened if not)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 2.0));
  cmd->add_flag("--allow-cavitation", policy.allow_cavitation,
                "count a physical design feasible even when a pressure falls below "
                "cavitation_pressure (still flagged)");
  cmd->add_flag("--allow-lift-off", policy.allow_lift_off,
                "count a physical design feasible even when a tyre leaves the road (still "
                "flagged)");
}

nlohmann::json plots_json(const std::vector<physical::PlotFiles>& plots) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : plots) {
    nlohmann::json e = {
        {"csv", p.csv.string()}, {"script", p.script.string()}, {"rendered", p.rendered}};
    if (p.rendered) {
      e["png"] = p.png.string();
      e["svg"] = p.svg.string();
    } else {
      e["error"] = p.message;
    }
    j.push_back(e);
  }
  return j;
}

std::filesystem::path physical_store_path(const std::filesystem::path& out_dir) {
  return out_dir / "physical_runs.jsonl";
}

PhysicalProgressPrinter::PhysicalProgressPrinter(bool terminal, bool quiet)
    : terminal_(terminal), quiet_(quiet) {}

PhysicalProgressPrinter::~PhysicalProgressPrinter() {
  if (printed_ && terminal_) std::cerr << "\n";
}

void PhysicalProgressPrinter::update(const study::PhysicalProgress& p) {
  if (quiet_) return;
  const auto now = Clock::now();
  // A terminal gets one line rewritten a few times a second; a log a line every 10 s.
  const double every = terminal_ ? 0.25 : 10.0;
  if (printed_ && std::chrono::duration<double>(now - last_).count() < every &&
      p.evaluations < p.budget)
    return;
  last_ = now;
  printed_ = true;
  const double rate = p.seconds > 0 ? static_cast<double>(p.evaluations) / p.seconds : 0.0;
  const double left =
      rate > 0 ? static_cast<double>(std::max(0L, p.budget - p.evaluations)) / rate : 0.0;
  std::ostringstream line;
  line << "physical stage: " << p.evaluations << "/" << p.budget << " evaluations, "
       << static_cast<long>(p.seconds) << " s, at most " << static_cast<long>(left + 0.5)
       << " s left";
  if (terminal_) {
    std::cerr << "\r" << line.str() << "   " << std::flush;
  } else {
    std::cerr << line.str() << "\n";
  }
}

nlohmann::json run_physical_stage_for_design(const PhysicalStageRequest& request) {
  const SpNetwork network = parse_sp_network(request.network, "physical stage network");
  std::map<std::string, double> values = request.linear_values;
  if (!values.count("C_A")) values["C_A"] = request.vehicle.C_A;
  std::optional<study::ResultStore> store;
  if (!request.store_path.empty())
    store.emplace(request.store_path.string(), study::kPhysicalResultFormat,
                  study::physical_record_problem);
  if (store && store->skipped_lines() > 0) std::cerr << "note: " << store->rejected_note() << "\n";
  study::PhysicalStageReport rep;
  {
    PhysicalProgressPrinter printer(::isatty(STDERR_FILENO) == 1, request.quiet);
    rep = study::run_physical_stage(request.vehicle, request.params, network, values,
                                    request.options, store ? &*store : nullptr,
                                    [&](const study::PhysicalProgress& p) { printer.update(p); });
  }
  nlohmann::json j = rep.to_json();
  // The table with every design's flags (cavitation, tyre lift-off, ...) and whether the
  // realised gain exceeds the solver's uncertainty: printed by design and put in report.md.
  j["summary"] = "realised network: " + request.network + "\n" + rep.table();
  if (!request.out_dir.empty())
    j["plots"] = plots_json(study::write_stage_plots(rep, request.out_dir));
  return j;
}

}  // namespace hisnet::cli
