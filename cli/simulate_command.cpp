#include "cli/simulate_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/host_placement.h"
#include "cli/load_case_flags.h"
#include "cli/model_settings.h"
#include "cli/network_model_argument.h"
#include "cli/option_names.h"
#include "cli/report/atomic_file.h"
#include "cli/report/mat_file.h"
#include "cli/simulation_case.h"
#include "network/errors.h"
#include "runtime/errors.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/numerics/metrics.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/simulator.h"
#include "runtime/vehicle/cost_evaluator.h"

namespace hisnet::cli {

namespace {

struct SimulateFlags {
  std::string network = "R";
  std::vector<std::string> set;
  std::string vehicle;
  HostPlacement placement;
  SimulationCase load_case;
  bool json = false;
  std::string csv;
  std::string mat;  ///< --mat FILE ("" = none)
};

// --csv FILE: every output's time history (SI), written atomically.
void write_history_csv(const std::string& path, const runtime::SimulationResult& r) {
  std::string text = "t_s";
  for (const auto& n : r.output_names) text += "," + n;
  text += "\n";
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    text += fmt::format("{:.6g}", r.time[k]);
    for (Eigen::Index j = 0; j < r.outputs.cols(); ++j) {
      text += fmt::format(",{:.10g}", r.outputs(static_cast<Eigen::Index>(k), j));
    }
    text += "\n";
  }
  try {
    report::write_file_atomically(path, text);
  } catch (const UserError& e) {
    throw UserError("--csv " + path + ": " + e.what());
  }
}

// --mat FILE: the time histories with the state space that produced them, so that MATLAB's or
// Octave's lsim(ss(A, B, C, D), u, t) + D1 du reproduces y (README.md, "MATLAB, Octave and
// Python"). Samples are rows, as lsim takes them.
void write_history_mat(report::MatFileWriter& mat, const SimulateFlags& f,
                       const std::string& network, const runtime::StateSpace& ss,
                       const runtime::InputHistory& history, const runtime::SimulationResult& r,
                       const runtime::OutputMetrics& m) {
  mat.vector("t", r.time);
  mat.matrix("u", history.u.transpose());
  mat.matrix("du", history.du.transpose());
  // The left rates differ from du only at kinks; the history keeps them only when it has some.
  mat.matrix("du_left",
             history.du_left.size() == 0 ? history.du.transpose() : history.du_left.transpose());
  mat.matrix("y", r.outputs);  // columns: output_names, the state space's (r.output_names)
  mat.vector("peak", m.peak_abs);
  mat.vector("rms", m.rms);
  report::write_state_space(mat, ss);
  mat.text("network", network);
  mat.text("scenario", f.load_case.scenario);
  mat.scalar("step", history.step);
  mat.commit();
}

void run_simulate(const SimulateFlags& f) {
  const CheckedSimulationCase checked = check_simulation_case(f.load_case);
  const ModelSettings settings = read_model_settings(f.vehicle, f.set);
  const NetworkModelArgument network = model_for_placement(f.network, f.placement);
  if (network.netlist) check_netlist_values(*network.netlist, settings.element_values);
  const runtime::NetworkModel& model = network.model;
  const std::vector<double> bound = model.bind(settings.vehicle, settings.element_values);
  // Opened before the simulation: a folder that cannot take the file fails at once.
  std::optional<report::MatFileWriter> mat;
  if (!f.mat.empty()) mat.emplace(f.mat, "--mat");
  const SimulationRun run = simulate_case(f.load_case, checked, model, settings.vehicle, bound);
  const runtime::SimulationResult& r = run.result;
  const runtime::OutputMetrics& m = run.metrics;
  const runtime::CostOptions& cost = checked.cost;
  if (!f.csv.empty()) write_history_csv(f.csv, r);
  if (mat) write_history_mat(*mat, f, model.expr(), run.ss, run.history, r, m);
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < model.parameters().size(); ++i) {
    values[model.parameters()[i]] = bound[i];
  }
  if (f.json) {
    nlohmann::ordered_json outputs = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < m.names.size(); ++i) {
      outputs[m.names[i]] = {
          {"peak", m.peak_abs[i]}, {"rms", m.rms[i]}, {"unit", output_unit(m.names[i])}};
    }
    nlohmann::ordered_json j{
        {"network", model.expr()}, {"id", model.id()},         {"scenario", f.load_case.scenario},
        {"values", values},        {"samples", r.time.size()}, {"step_s", cost.step},
        {"outputs", outputs}};
    if (!f.csv.empty()) j["csv"] = f.csv;
    if (!f.mat.empty()) j["mat"] = f.mat;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("{} response of {} ({}), {} samples at h = {} s\n", f.load_case.scenario,
                           model.id(), model.expr(), r.time.size(), cost.step);
  std::cout << "values:";
  for (std::size_t i = 0; i < model.parameters().size(); ++i) {
    std::cout << fmt::format(" {} = {:.4g}", model.parameters()[i], bound[i]);
  }
  std::cout << fmt::format("\n{:<9} {:>14} {:>14}  unit\n", "output", "peak |y|", "RMS");
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    std::cout << fmt::format("{:<9} {:>14.6g} {:>14.6g}  {}", m.names[i], m.peak_abs[i], m.rms[i],
                             output_unit(m.names[i]));
    if (m.names[i] == "theta") {
      std::cout << fmt::format("   (peak {:.4f} deg)", m.peak_abs[i] * 180.0 / M_PI);
    }
    std::cout << "\n";
  }
  if (!f.csv.empty()) std::cout << "wrote " << f.csv << "\n";
  if (!f.mat.empty()) std::cout << "wrote " << f.mat << "\n";
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto f = std::make_shared<SimulateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "One time response (bump, fishhook or rough road) of one network: peak and "
      "RMS of every output");
  add_model_options(*cmd, f->network, f->set, f->vehicle);
  add_host_placement_options(*cmd, f->placement);
  add_simulation_case_options(cmd, f->load_case);
  cmd->add_flag("--json", f->json, "print JSON");
  cmd->add_option("--csv", f->csv, "write the time histories (all outputs, SI) to FILE");
  cmd->add_option(
         "--mat", f->mat,
         "write the time histories (t, u, du, du_left, y), the names, peaks and RMS, and the "
         "state space (A, B, C, D, D1) to a MAT-file (MATLAB, Octave, scipy)")
      ->type_name("FILE");
  cmd->callback([f]() { run_simulate(*f); });
}

}  // namespace hisnet::cli
