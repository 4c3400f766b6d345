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
  std::string scenario;
  LoadCaseFlags load;
  std::string road_class = "C";
  double road_speed = 20.0;
  double road_duration = 10.0;
  std::uint64_t road_seed = 1;
  bool json = false;
  std::string csv;
  std::string mat;    ///< --mat FILE ("" = none)
  OptionNames names;  ///< which option gave each field (for error messages)
};

const char* unit_of(const std::string& output) {
  if (output == "z_s" || output == "Delta_L" || output == "Delta_R") return "m";
  if (output == "theta") return "rad";
  if (output == "zdd_s") return "m/s^2";
  return "N";
}

// The rough road of --scenario road, checked (its sample count included) before any work.
runtime::RoughRoadOptions road_options(const SimulateFlags& f, double step) {
  runtime::RoughRoadOptions road;
  if (f.scenario != "road") return road;
  f.names.check([&] {
    road.road_class = runtime::parse_road_class(f.road_class);
    road.speed = f.road_speed;
    road.duration = f.road_duration;
    road.seed = f.road_seed;
    road.validate();
  });
  if (road.duration / step > runtime::kMaxSamples) {
    throw ValueError("--step " + runtime::format_number(step) + " with --road-duration " +
                     runtime::format_number(road.duration) + " asks for more than " +
                     runtime::format_number(runtime::kMaxSamples) + " samples; use a step >= " +
                     runtime::format_number(road.duration / runtime::kMaxSamples) + " s");
  }
  return road;
}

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
  mat.text("scenario", f.scenario);
  mat.scalar("step", history.step);
  mat.commit();
}

void run_simulate(const SimulateFlags& f) {
  const runtime::CostOptions cost = load_case_options(f.load);
  f.names.check([&] { cost.validate(); });
  const runtime::RoughRoadOptions road = road_options(f, cost.step);
  const ModelSettings settings = read_model_settings(f.vehicle, f.set);
  const NetworkModelArgument network = model_for_placement(f.network, f.placement);
  if (network.netlist) check_netlist_values(*network.netlist, settings.element_values);
  const runtime::NetworkModel& model = network.model;
  const std::vector<double> bound = model.bind(settings.vehicle, settings.element_values);
  // Opened before the simulation: a folder that cannot take the file fails at once.
  std::optional<report::MatFileWriter> mat;
  if (!f.mat.empty()) mat.emplace(f.mat, "--mat");
  const runtime::StateSpace ss = model.state_space(settings.vehicle, bound);
  runtime::InputHistory history;
  if (f.scenario == "bump") {
    history = runtime::Bump(cost.bump).input_history(cost.step);
  } else if (f.scenario == "fishhook") {
    history = runtime::Fishhook(cost.fishhook).input_history(settings.vehicle, cost.step);
  } else {
    history = runtime::RoughRoad(road).input_history(cost.step);
  }
  const runtime::SimulationResult r = runtime::simulate(ss, history, {cost.step, cost.hold});
  if (!r.ok()) {
    throw SingularNetworkError("the " + f.scenario + " response of " + model.expr() +
                               " cannot be simulated: " + r.message);
  }
  const runtime::OutputMetrics m = runtime::output_metrics(r);
  if (!f.csv.empty()) write_history_csv(f.csv, r);
  if (mat) write_history_mat(*mat, f, model.expr(), ss, history, r, m);
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < model.parameters().size(); ++i) {
    values[model.parameters()[i]] = bound[i];
  }
  if (f.json) {
    nlohmann::ordered_json outputs = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < m.names.size(); ++i) {
      outputs[m.names[i]] = {
          {"peak", m.peak_abs[i]}, {"rms", m.rms[i]}, {"unit", unit_of(m.names[i])}};
    }
    nlohmann::ordered_json j{{"network", model.expr()},  {"id", model.id()},
                             {"scenario", f.scenario},   {"values", values},
                             {"samples", r.time.size()}, {"step_s", cost.step},
                             {"outputs", outputs}};
    if (!f.csv.empty()) j["csv"] = f.csv;
    if (!f.mat.empty()) j["mat"] = f.mat;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("{} response of {} ({}), {} samples at h = {} s\n", f.scenario,
                           model.id(), model.expr(), r.time.size(), cost.step);
  std::cout << "values:";
  for (std::size_t i = 0; i < model.parameters().size(); ++i) {
    std::cout << fmt::format(" {} = {:.4g}", model.parameters()[i], bound[i]);
  }
  std::cout << fmt::format("\n{:<9} {:>14} {:>14}  unit\n", "output", "peak |y|", "RMS");
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    std::cout << fmt::format("{:<9} {:>14.6g} {:>14.6g}  {}", m.names[i], m.peak_abs[i], m.rms[i],
                             unit_of(m.names[i]));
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
  cmd->add_option("--scenario", f->scenario, "load case")
      ->required()
      ->check(CLI::IsMember({"bump", "fishhook", "road"}));
  // A simulation has no cost J: no --cost.
  add_load_case_options(cmd, f->load, f->names, CostNormFlag::kWithout);
  add_field_option(cmd, f->names, "--road-class", "rough_road.class", f->road_class,
                   "ISO 8608 class A..H");
  add_field_option(cmd, f->names, "--road-speed", "rough_road.speed", f->road_speed,
                   "speed on the rough road (m/s)");
  add_field_option(cmd, f->names, "--road-duration", "rough_road.duration", f->road_duration,
                   "rough-road window (s)");
  cmd->add_option("--road-seed", f->road_seed, "seed of the road phases")->capture_default_str();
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
