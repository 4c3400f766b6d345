#include "cli/realise_command.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/model_provider.h"
#include "cli/model_settings.h"
#include "cli/network_input.h"
#include "network/errors.h"
#include "network/sp_network.h"
#include "study/linear_start.h"
#include "study/physical_study.h"
#include "runtime/errors.h"
#include "runtime/models/network_model.h"

namespace hisnet::cli {
namespace {

struct RealiseOptions {
  std::string candidate;
  std::string values;
  std::string out;
  int budget = 1500;
  int linear_budget = 3000;
  std::uint64_t seed = 1;
  bool json = false;
  std::string vehicle;
  std::vector<std::string> set;
  std::string physical;
  bool serial = false;
};

study::PhysicalStageOptions stage_options(int budget, std::uint64_t seed) {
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

physical::PhysicalParameters read_physical(const std::string& file) {
  physical::PhysicalParameters p;
  if (file.empty()) return p;
  p.apply_json(read_json_file(file, "physical parameter"), file);
  return p;
}

void run_realise(const RealiseOptions& o) {
  if (o.budget < 10)
    throw runtime::OptionError("--budget = " + std::to_string(o.budget) +
                               " is out of range [10, 1e7] (evaluations per optimisation)");
  const ModelSettings settings = read_model_settings(o.vehicle, o.set);
  // CANDIDATE: an id (N1..N17, "benchmark") or an expression; the model is needed for the
  // linear optimisation when --values is not given.
  std::string expr;
  std::map<std::string, double> values = settings.element_values;
  if (!o.values.empty())
    for (const auto& [k, v] : parse_assignments(o.values)) values[k] = v;
  nlohmann::json linear;
  bool need_linear = false;
  std::unique_ptr<runtime::NetworkModel> model;
  try {
    model =
        std::make_unique<runtime::NetworkModel>(runtime::NetworkModel::find_builtin(o.candidate));
  } catch (const runtime::OptionError&) {
  }
  if (model) {
    expr = model->id() == "benchmark" ? "R" : model->expr();
  } else {
    expr = parse_sp_network(o.candidate, "CANDIDATE").to_string();
  }
  const SpNetwork network = parse_sp_network(expr, "CANDIDATE");
  for (const auto& name : network.element_names())
    if (!values.count(name)) need_linear = true;
  if (need_linear) {
    if (!values.empty())
      throw runtime::ParameterError(
          "--values gives some but not all element values of '" + expr + "'; give every element (" +
          [&] {
            std::string s;
            for (const auto& n : network.element_names()) s += (s.empty() ? "" : ", ") + n;
            return s;
          }() +
          ") and optionally C_A, or none to start from a linear optimisation");
    if (!model)
      model =
          std::make_unique<runtime::NetworkModel>(runtime::model_for_text(model_provider(), expr));
    std::cerr << "hisnet realise: no --values; optimising the linear network " << expr << " first ("
              << o.linear_budget << " evaluations)\n";
    const study::LinearStart ls =
        study::optimise_linear_network(*model, settings.vehicle, o.linear_budget, o.seed);
    values = ls.values;
    linear = {{"J", ls.J},
              {"peak_roll_deg", ls.peak_roll * 180.0 / 3.14159265358979323846},
              {"network_benchmark_J", ls.J_benchmark},
              {"improvement_vs_network_benchmark_pct", 100.0 * (1.0 - ls.J / ls.J_benchmark)},
              {"values", ls.values},
              {"optimisation", ls.optimisation}};
  }
  if (!values.count("C_A")) values["C_A"] = settings.vehicle.C_A;

  PhysicalStageRequest req;
  req.network = expr;
  req.linear_values = values;
  req.vehicle = settings.vehicle;
  req.params = read_physical(o.physical);
  req.out_dir = o.out;
  req.budget = o.budget;
  req.seed = o.seed;
  study::PhysicalStageOptions so = stage_options(req.budget, req.seed);
  so.parallel = !o.serial;
  const study::PhysicalStageReport rep =
      study::run_physical_stage(req.vehicle, req.params, network, req.linear_values, so);
  nlohmann::json j = rep.to_json();
  if (!linear.is_null()) j["linear_start"] = linear;
  if (!req.out_dir.empty()) {
    j["plots"] = plots_json(study::write_stage_plots(rep, req.out_dir));
    std::ofstream f(req.out_dir / "physical.json");
    f << j.dump(2) << "\n";
    if (!f) throw Error("cannot write " + (req.out_dir / "physical.json").string());
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "Physical realisation of " << expr << " (docs/MODEL.md §9)\n" << rep.table();
  std::cout << "realised vs optimised physical benchmark: " << (rep.improvement_pct >= 0 ? "" : "+")
            << rep.improvement_pct << " % in J\n";
  if (!rep.realised.adjustments.empty())
    for (const auto& a : rep.realised.adjustments) std::cout << "start: " << a << "\n";
  for (const auto& a : rep.assessment)
    for (const auto& f : a.flags) std::cout << "assessment (" << a.design << "): " << f << "\n";
  std::cout << "time: " << rep.seconds << " s (sizing " << rep.seconds_sizing << ", optimisation "
            << rep.seconds_optimisation << ", assessment " << rep.seconds_assessment << ")\n";
  if (!req.out_dir.empty())
    std::cout << "plots and physical.json in " << req.out_dir.string() << "\n";
}

}  // namespace

nlohmann::json run_physical_stage_for_design(const PhysicalStageRequest& request) {
  const SpNetwork network = parse_sp_network(request.network, "physical stage network");
  std::map<std::string, double> values = request.linear_values;
  if (!values.count("C_A")) values["C_A"] = request.vehicle.C_A;
  const study::PhysicalStageReport rep =
      study::run_physical_stage(request.vehicle, request.params, network, values,
                                   stage_options(request.budget, request.seed));
  nlohmann::json j = rep.to_json();
  if (!request.out_dir.empty())
    j["plots"] = plots_json(study::write_stage_plots(rep, request.out_dir));
  return j;
}

void add_realise_command(CLI::App& app) {
  auto o = std::make_shared<RealiseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "realise",
      "Physical realisation (docs/MODEL.md §9): the physical benchmark, its optimised accumulator "
      "branch, and CANDIDATE built from orifices, pipes and dual-spring devices, optimised on "
      "the nonlinear model");
  cmd->add_option("CANDIDATE", o->candidate,
                  "network at the accumulator inlet: an id N1..N17 or an expression such as "
                  "'C | (R + I)'")
      ->required();
  cmd->add_option("--values", o->values,
                  "linear optimum R=...,I=...,C=...,C_A=... to start from (default: optimise the "
                  "linear network first)");
  cmd->add_option("--out", o->out, "folder for the plots (PNG, SVG, CSV) and physical.json");
  cmd->add_option("--budget", o->budget, "cost evaluations per physical optimisation")
      ->capture_default_str();
  cmd->add_option("--linear-budget", o->linear_budget,
                  "evaluations of the linear optimisation (without --values)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the stochastic optimiser stages")
      ->capture_default_str();
  cmd->add_option("--vehicle", o->vehicle, "JSON file overriding vehicle/HIS parameters");
  cmd->add_option("--set", o->set, "vehicle parameters NAME=VALUE,...");
  cmd->add_option("--physical", o->physical,
                  "JSON file overriding physical parameters (physical/physical_parameters.h)");
  cmd->add_flag("--serial", o->serial, "run the two optimisations one after the other");
  cmd->add_flag("--json", o->json, "print the report JSON");
  cmd->callback([o]() { run_realise(*o); });
}

}  // namespace hisnet::cli
