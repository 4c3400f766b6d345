#include "cli/physical_stage.h"

#include <iostream>
#include <optional>

#include "network/sp_network.h"
#include "study/record_checks.h"

namespace hisnet::cli {

study::PhysicalStageOptions physical_stage_options(int budget, std::uint64_t seed) {
  study::PhysicalStageOptions o;
  o.budget = budget;
  o.seed = seed;
  return o;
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

nlohmann::json run_physical_stage_for_design(const PhysicalStageRequest& request) {
  const SpNetwork network = parse_sp_network(request.network, "physical stage network");
  std::map<std::string, double> values = request.linear_values;
  if (!values.count("C_A")) values["C_A"] = request.vehicle.C_A;
  std::optional<study::ResultStore> store;
  if (!request.store_path.empty())
    store.emplace(request.store_path.string(), study::kPhysicalResultFormat,
                  study::physical_record_problem);
  if (store && store->skipped_lines() > 0) std::cerr << "note: " << store->rejected_note() << "\n";
  const study::PhysicalStageReport rep = study::run_physical_stage(
      request.vehicle, request.params, network, values, request.options, store ? &*store : nullptr);
  nlohmann::json j = rep.to_json();
  // The table with every design's flags (cavitation, tyre lift-off, ...) and whether the
  // realised gain exceeds the solver's uncertainty: printed by design and put in report.md.
  j["summary"] = "realised network: " + request.network + "\n" + rep.table();
  if (!request.out_dir.empty())
    j["plots"] = plots_json(study::write_stage_plots(rep, request.out_dir));
  return j;
}

}  // namespace hisnet::cli
