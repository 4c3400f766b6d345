#include "cli/full_car_command.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli/host_placement.h"
#include "cli/model_settings.h"
#include "cli/network_model_argument.h"
#include "network/errors.h"
#include "runtime/errors.h"
#include "runtime/load_cases/full_car_load_cases.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/numerics/metrics.h"
#include "runtime/numerics/simulator.h"
#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/full_car_port_model.h"

namespace hisnet::cli {

namespace {

struct FullCarOptions {
  std::string network = "benchmark";
  std::vector<std::string> set;
  std::string vehicle;
  std::string layout = "both";
  std::string scenario = "static";
  std::string corner = "FR";
  bool across = false;
  bool json = false;
  std::string road_class = "C";
  double road_speed = 20.0;
  const CLI::Option* corner_flag = nullptr;  ///< to refuse --bump-* without --scenario bump
  const CLI::App* command = nullptr;         ///< to refuse --road-* without --scenario road
  HostPlacement placement;                   ///< a full-car host (docs/MODEL.md §3.9)
};

// The input history of a time-domain scenario (docs/MODEL.md §5.7), 2 ms steps.
constexpr double kStep = 2e-3;

runtime::InputHistory scenario_history(const FullCarOptions& o,
                                       const runtime::FullCarParameters& p) {
  if (o.scenario == "bump") {
    int corner = 0;
    while (runtime::full_car::kCornerNames[static_cast<std::size_t>(corner)] != o.corner) ++corner;
    return runtime::full_car_bump(
        runtime::BumpOptions{}, static_cast<runtime::full_car::Corner>(corner), o.across, p, kStep);
  }
  if (o.scenario == "fishhook") return runtime::full_car_fishhook({}, p, kStep);
  if (o.scenario == "warp") return runtime::full_car_warp({}, kStep);
  return runtime::full_car_braking({}, p, kStep);
}

// The ISO 8608 road of --road-class and --road-speed (the other fields the defaults).
runtime::RoughRoadOptions road_of(const FullCarOptions& o) {
  runtime::RoughRoadOptions road;
  try {
    road.road_class = runtime::parse_road_class(o.road_class);
  } catch (const runtime::OptionError& e) {
    throw ValueError("--road-class " + o.road_class + ": " + e.detail());
  }
  road.speed = o.road_speed;
  try {
    road.validate();
  } catch (const runtime::OptionError& e) {
    throw ValueError("--road-speed: " + e.detail());
  }
  return road;
}

// The stationary RMS of every output on the four-wheel road (docs/MODEL.md §5.7), one column
// per layout.
void print_road(
    const FullCarOptions& o, const runtime::FullCarParameters& p,
    const std::vector<std::pair<std::string, std::vector<runtime::FullCarPipeline>>>& layouts,
    const runtime::NetworkModel& model) {
  const runtime::RoughRoadOptions road = road_of(o);
  const std::string road_class(1, "ABCDEFGH"[static_cast<int>(road.road_class)]);
  std::vector<Eigen::VectorXd> rms;
  for (const auto& [name, pipelines] : layouts) {
    const runtime::StateSpace ss = runtime::full_car_port_state_space(p, pipelines);
    std::string why;
    if (!runtime::is_stable(ss, &why)) {
      throw SingularNetworkError("the road response of " + model.expr() + " (" + name +
                                 ") has no stationary state: " + why);
    }
    rms.push_back(runtime::full_car_road_rms(ss, p, road));
  }
  const double delay = p.wheelbase() / road.speed;
  if (o.json) {
    nlohmann::ordered_json j{{"network", model.expr()},
                             {"scenario", "road"},
                             {"road_class", road_class},
                             {"road_speed_m_per_s", road.speed},
                             {"wheelbase_delay_s", delay}};
    nlohmann::ordered_json ls = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < layouts.size(); ++i) {
      nlohmann::ordered_json values = nlohmann::ordered_json::object();
      for (std::size_t k = 0; k < runtime::full_car::kOutputNames.size(); ++k) {
        values[std::string(runtime::full_car::kOutputNames[k])] =
            rms[i](static_cast<Eigen::Index>(k));
      }
      ls.push_back({{"layout", layouts[i].first}, {"rms", values}});
    }
    j["layouts"] = ls;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format(
      "full car, {} ({}), ISO 8608 class {} road at {} m/s (the rear wheels {:.4f} s behind the "
      "front): stationary RMS per layout\n\n",
      model.id(), model.expr(), road_class, road.speed, delay);
  std::string header = fmt::format("{:<10}", "output");
  for (const auto& [name, pipelines] : layouts) header += fmt::format("  {:>14}", name);
  std::cout << header << "\n";
  for (std::size_t k = 0; k < runtime::full_car::kOutputNames.size(); ++k) {
    std::string line = fmt::format("{:<10}", runtime::full_car::kOutputNames[k]);
    for (const auto& r : rms) line += fmt::format("  {:>14.6g}", r(static_cast<Eigen::Index>(k)));
    std::cout << line << "\n";
  }
  std::cout << "\nz_s and theta follow the road's long waves (two independent tracks roll the road "
               "itself): their RMS measures the road model's low corner (n_min) more than the "
               "suspension (docs/MODEL.md §5.6)\n";
}

// The frequency responses of the study's four load paths (docs/MODEL.md §5.8): the FR strut
// force and the body's acceleration per metre of FR road input, roll per unit roll moment and
// pitch per unit pitch moment, |H(j 2 pi f)| from the direct Laplace-domain solve, 0.1 to 30 Hz
// (200 points, log-spaced), CSV on stdout (or JSON).
struct Channel {
  runtime::full_car::Output out;
  runtime::full_car::Input in;
  const char* unit;
};
constexpr std::array<Channel, 4> kChannels{{
    {runtime::full_car::kFFR, runtime::full_car::kZrFR, "N/m"},
    {runtime::full_car::kZddS, runtime::full_car::kZrFR, "1/s^2"},
    {runtime::full_car::kTheta, runtime::full_car::kMx, "rad/(N m)"},
    {runtime::full_car::kPhi, runtime::full_car::kMy, "rad/(N m)"},
}};

std::string channel_name(const Channel& c) {
  return std::string(runtime::full_car::kOutputNames[static_cast<std::size_t>(c.out)]) + "/" +
         std::string(runtime::full_car::kInputNames[static_cast<std::size_t>(c.in)]);
}

void print_frequency(
    const FullCarOptions& o, const runtime::FullCarParameters& p,
    const std::vector<std::pair<std::string, std::vector<runtime::FullCarPipeline>>>& layouts,
    const runtime::NetworkModel& model) {
  constexpr int kPoints = 200;
  constexpr double kLow = 0.1, kHigh = 30.0;
  std::vector<double> f(kPoints);
  for (int k = 0; k < kPoints; ++k) {
    f[static_cast<std::size_t>(k)] = kLow * std::pow(kHigh / kLow, k / double(kPoints - 1));
  }
  // magnitude[layout][channel][k]
  std::vector<std::vector<std::vector<double>>> magnitude;
  for (const auto& [name, pipelines] : layouts) {
    std::string why;
    if (!runtime::is_stable(runtime::full_car_port_state_space(p, pipelines), &why)) {
      throw SingularNetworkError("the frequency response of " + model.expr() + " (" + name +
                                 ") is not a steady state: " + why);
    }
    std::vector<std::vector<double>> per(kChannels.size(), std::vector<double>(kPoints));
    for (int k = 0; k < kPoints; ++k) {
      const std::complex<double> s(0.0, 2.0 * M_PI * f[static_cast<std::size_t>(k)]);
      const Eigen::MatrixXcd H = runtime::full_car_port_frequency_response(p, pipelines, s);
      for (std::size_t c = 0; c < kChannels.size(); ++c) {
        per[c][static_cast<std::size_t>(k)] = std::abs(H(kChannels[c].out, kChannels[c].in));
      }
    }
    magnitude.push_back(std::move(per));
  }
  if (o.json) {
    nlohmann::ordered_json j{{"network", model.expr()}, {"scenario", "frequency"}, {"f_Hz", f}};
    nlohmann::ordered_json ls = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < layouts.size(); ++i) {
      nlohmann::ordered_json r = nlohmann::ordered_json::object();
      for (std::size_t c = 0; c < kChannels.size(); ++c) {
        r[channel_name(kChannels[c])] = {{"unit", kChannels[c].unit},
                                         {"magnitude", magnitude[i][c]}};
      }
      ls.push_back({{"layout", layouts[i].first}, {"responses", r}});
    }
    j["layouts"] = ls;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::string header = "f_Hz";
  for (const auto& [name, pipelines] : layouts) {
    for (const Channel& c : kChannels) header += "," + name + ":" + channel_name(c);
  }
  std::cout << "# full car, " << model.id() << " (" << model.expr()
            << "): |H(j 2 pi f)| from the direct Laplace-domain solve (docs/MODEL.md §2.1)\n"
            << header << "\n";
  for (int k = 0; k < kPoints; ++k) {
    std::string line = fmt::format("{:.6g}", f[static_cast<std::size_t>(k)]);
    for (std::size_t i = 0; i < layouts.size(); ++i) {
      for (std::size_t c = 0; c < kChannels.size(); ++c) {
        line += fmt::format(",{:.9g}", magnitude[i][c][static_cast<std::size_t>(k)]);
      }
    }
    std::cout << line << "\n";
  }
}

// Peak |y| of every output over the scenario, one column per layout.
void print_scenario(
    const FullCarOptions& o, const runtime::FullCarParameters& p,
    const std::vector<std::pair<std::string, std::vector<runtime::FullCarPipeline>>>& layouts,
    const runtime::NetworkModel& model) {
  const runtime::InputHistory history = scenario_history(o, p);
  std::vector<runtime::OutputMetrics> metrics;
  for (const auto& [name, pipelines] : layouts) {
    const runtime::SimulationResult r =
        runtime::simulate(runtime::full_car_port_state_space(p, pipelines), history, {kStep, {}});
    if (!r.ok()) {
      throw SingularNetworkError("the " + o.scenario + " response of " + model.expr() + " (" +
                                 name + ") cannot be simulated: " + r.message);
    }
    metrics.push_back(runtime::output_metrics(r));
  }
  if (o.json) {
    nlohmann::ordered_json j{{"network", model.expr()}, {"scenario", o.scenario}};
    if (o.scenario == "bump") {
      j["bump_corner"] = o.corner;
      j["bump_across"] = o.across;
    }
    nlohmann::ordered_json ls = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < layouts.size(); ++i) {
      nlohmann::ordered_json peaks = nlohmann::ordered_json::object();
      for (const auto name : runtime::full_car::kOutputNames) {
        peaks[std::string(name)] = metrics[i].peak_of(name);
      }
      ls.push_back({{"layout", layouts[i].first}, {"peak", peaks}});
    }
    j["layouts"] = ls;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format(
      "full car, {} ({}), scenario {}{}: peak |y| per layout\n\n", model.id(), model.expr(),
      o.scenario,
      o.scenario == "bump" ? " under " + o.corner + (o.across ? " (and the rear behind it)" : "")
                           : "");
  std::string header = fmt::format("{:<10}", "output");
  for (const auto& [name, pipelines] : layouts) header += fmt::format("  {:>14}", name);
  std::cout << header << "\n";
  for (const auto name : runtime::full_car::kOutputNames) {
    std::string line = fmt::format("{:<10}", name);
    for (const auto& m : metrics) line += fmt::format("  {:>14.6g}", m.peak_of(name));
    std::cout << line << "\n";
  }
}

// The static stiffness of one layout (docs/MODEL.md §3.8), from the direct solve at s = 0:
// roll M_x / theta and pitch M_y / phi of the body against the ground, and warp, the FL tyre's
// force per unit of a road warp (FL and RR up, FR and RL down).
struct LayoutFigures {
  std::string layout;
  Eigen::Index states = 0;
  bool stable = false;
  std::string why;
  double roll = 0.0, pitch = 0.0, warp = 0.0;
};

LayoutFigures figures_of(const std::string& layout, const runtime::FullCarParameters& p,
                         const std::vector<runtime::FullCarPipeline>& pipelines) {
  namespace fc = runtime::full_car;
  LayoutFigures f;
  f.layout = layout;
  const runtime::StateSpace ss = runtime::full_car_port_state_space(p, pipelines);
  f.states = ss.num_states();
  f.stable = runtime::is_stable(ss, &f.why);
  const Eigen::MatrixXcd H = runtime::full_car_port_frequency_response(p, pipelines, 0.0);
  f.roll = 1.0 / H(fc::kTheta, fc::kMx).real();
  f.pitch = 1.0 / H(fc::kPhi, fc::kMy).real();
  f.warp = (H(fc::kFtFL, fc::kZrFL) - H(fc::kFtFL, fc::kZrFR) - H(fc::kFtFL, fc::kZrRL) +
            H(fc::kFtFL, fc::kZrRR))
               .real();
  return f;
}

void check_scenario_flags(const FullCarOptions& o) {
  for (const char* flag : {"--road-class", "--road-speed"}) {
    if (o.scenario != "road" && o.command != nullptr && o.command->count(flag) > 0) {
      throw ValueError(std::string(flag) + " applies to --scenario road only (--scenario " +
                       o.scenario + ")");
    }
  }
  if (o.scenario != "bump" &&
      ((o.corner_flag != nullptr && o.corner_flag->count() > 0) || o.across)) {
    throw ValueError("--bump-corner and --bump-across apply to --scenario bump only (--scenario " +
                     o.scenario + ")");
  }
  if (o.across && o.corner != "FL" && o.corner != "FR") {
    throw ValueError("--bump-across with --bump-corner " + o.corner +
                     ": only a front wheel's bump reaches a rear wheel a wheelbase later; use FL "
                     "or FR");
  }
}

// The layouts to build: a full-car host's own pipelines (its candidate at --replace), or the
// built-in cross-axle and per-axle layouts with the network at their accumulator branches.
std::vector<std::pair<std::string, std::vector<runtime::FullCarPipeline>>> layouts_of(
    const FullCarOptions& o, const runtime::NetworkModel& model, const ModelSettings& settings) {
  const runtime::VehicleParameters& v = settings.vehicle;
  const std::vector<double> bound = model.bind(v, settings.element_values);
  if (o.placement.given()) {
    return {{"host " + std::filesystem::path(o.placement.host).stem().string(),
             model.full_car_pipelines(v, bound)}};
  }
  const runtime::BranchOperator G = model.branch(bound);
  std::vector<std::pair<std::string, std::vector<runtime::FullCarPipeline>>> layouts;
  if (o.layout != "per-axle") {
    layouts.emplace_back("cross-axle", runtime::cross_axle_pipelines(v.R_u, v.R_l, G));
  }
  if (o.layout != "cross-axle") {
    layouts.emplace_back("per-axle", runtime::per_axle_pipelines(v.R_u, v.R_l, G));
  }
  return layouts;
}

void run_full_car(const FullCarOptions& o) {
  check_scenario_flags(o);
  if (o.placement.given()) {
    if (o.command != nullptr && o.command->count("--layout") > 0) {
      throw ValueError("--layout with --host " + o.placement.host +
                       ": the host's pipelines are the layout (docs/MODEL.md §3.9); drop one");
    }
  }
  // Validates the placement (--replace without --host, ...) and refuses a half-car host by name.
  const NetworkModelArgument network = model_for_placement(o.network, o.placement, true);
  const runtime::NetworkModel& model = network.model;
  if (model.is_port_model() && !model.is_full_car_host_model()) {
    throw ValueError("--network " + o.network +
                     ": a port model of a half-car host has no full-car form; the full car "
                     "takes a network at the accumulator branches or in a full-car --host");
  }
  const ModelSettings settings = read_model_settings(o.vehicle, o.set);
  if (network.netlist) check_netlist_values(*network.netlist, settings.element_values);
  const runtime::VehicleParameters& v = settings.vehicle;
  const runtime::FullCarParameters p = runtime::FullCarParameters::with_front_axle(v);
  const auto layouts = layouts_of(o, model, settings);
  if (o.scenario == "road") {
    print_road(o, p, layouts, model);
    return;
  }
  if (o.scenario == "frequency") {
    print_frequency(o, p, layouts, model);
    return;
  }
  if (o.scenario != "static") {
    print_scenario(o, p, layouts, model);
    return;
  }
  std::vector<LayoutFigures> rows;
  for (const auto& [name, pipelines] : layouts) rows.push_back(figures_of(name, p, pipelines));

  if (o.json) {
    nlohmann::ordered_json table = nlohmann::ordered_json::array();
    for (const LayoutFigures& f : rows) {
      nlohmann::ordered_json j{{"layout", f.layout},
                               {"states", f.states},
                               {"stable", f.stable},
                               {"roll_stiffness_Nm_per_rad", f.roll},
                               {"pitch_stiffness_Nm_per_rad", f.pitch},
                               {"warp_stiffness_N_per_m", f.warp}};
      if (!f.stable) j["unstable_reason"] = f.why;
      table.push_back(j);
    }
    std::cout << nlohmann::ordered_json{{"network", model.expr()},
                                        {"front_axle", "the half-car (docs/MODEL.md §2.1)"},
                                        {"m_s", p.m_s},
                                        {"a", p.a},
                                        {"b", p.b},
                                        {"layouts", table}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << fmt::format(
      "full car (docs/MODEL.md §2.1): {} ({}){}; m_s = {:.1f} kg, a = "
      "{:.3f} m, b = {:.3f} m, the front axle the half-car\n\n",
      model.id(), model.expr(), model.is_port_model() ? "" : " at the accumulator branches", p.m_s,
      p.a, p.b);
  std::cout << fmt::format("{:<11}  {:>6}  {:>7}  {:>18}  {:>18}  {:>16}\n", "layout", "states",
                           "stable", "roll (kN m/rad)", "pitch (kN m/rad)", "warp (kN/m)");
  for (const LayoutFigures& f : rows) {
    std::cout << fmt::format("{:<11}  {:>6}  {:>7}  {:>18.4f}  {:>18.4f}  {:>16.4f}\n", f.layout,
                             f.states, f.stable ? "yes" : "no", f.roll / 1e3, f.pitch / 1e3,
                             f.warp / 1e3);
  }
  std::cout << "\nstatic, body against the ground (tyres in series); warp: the FL tyre's force "
               "per metre of road warp (FL and RR up, FR and RL down)\n";
  for (const LayoutFigures& f : rows) {
    if (!f.stable) std::cout << f.layout << ": not stable (" << f.why << ")\n";
  }
}

}  // namespace

void add_full_car_command(CLI::App& app) {
  auto o = std::make_shared<FullCarOptions>();
  CLI::App* cmd = app.add_subcommand(
      "full-car",
      "One network at the accumulator branches of the 7-DOF full car, cross-axle and per-axle "
      "layouts, or in a full-car host (--host, --replace): state size, stability, static roll, "
      "pitch and warp stiffness");
  add_model_options(*cmd, o->network, o->set, o->vehicle);
  add_host_placement_options(*cmd, o->placement);
  cmd->add_option("--layout", o->layout, "which HIS layouts to build (without --host)")
      ->check(CLI::IsMember({"both", "cross-axle", "per-axle"}))
      ->capture_default_str();
  cmd->add_option("--scenario", o->scenario,
                  "static: the stiffness table; bump, fishhook, braking, warp: peak |y| of every "
                  "output (docs/MODEL.md §5.7, the default load cases, 2 ms steps); road: the "
                  "stationary RMS of every output on the four-wheel ISO 8608 road, the rear "
                  "wheels a wheelbase behind; frequency: |H| of F_FR/z_rFR, zdd_s/z_rFR, "
                  "theta/M_x and phi/M_y, 0.1 to 30 Hz, as CSV")
      ->check(CLI::IsMember({"static", "bump", "fishhook", "braking", "warp", "road", "frequency"}))
      ->capture_default_str();
  o->corner_flag = cmd->add_option("--bump-corner", o->corner, "corner of the bump")
                       ->check(CLI::IsMember({"FL", "FR", "RL", "RR"}))
                       ->capture_default_str();
  cmd->add_flag("--bump-across", o->across,
                "the rear wheel on the bump's side meets it a wheelbase later (a bump across the "
                "lane; front corners only)");
  cmd->add_option("--road-class", o->road_class, "ISO 8608 class A..H of --scenario road")
      ->capture_default_str();
  cmd->add_option("--road-speed", o->road_speed, "speed on --scenario road (m/s)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON (full-precision numbers)");
  o->command = cmd;
  cmd->callback([o]() { run_full_car(*o); });
}

}  // namespace hisnet::cli
