#include "cli/physical_stage.h"

#include "network/sp_network.h"

namespace hisnet::cli {

physical::PhysicalStageOptions physical_stage_options(int budget, std::uint64_t seed) {
  physical::PhysicalStageOptions o;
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

nlohmann::json run_physical_stage_for_design(const PhysicalStageRequest& request) {
  const SpNetwork network = parse_sp_network(request.network, "physical stage network");
  std::map<std::string, double> values = request.linear_values;
  if (!values.count("C_A")) values["C_A"] = request.vehicle.C_A;
  const physical::PhysicalStageReport rep = physical::run_physical_stage(
      request.vehicle, request.params, network, values, request.options);
  nlohmann::json j = rep.to_json();
  if (!request.out_dir.empty())
    j["plots"] = plots_json(physical::write_stage_plots(rep, request.out_dir));
  return j;
}

}  // namespace hisnet::cli
