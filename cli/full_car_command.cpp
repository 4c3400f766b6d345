#include "cli/full_car_command.h"

#include <fmt/format.h>

#include <complex>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/model_settings.h"
#include "cli/network_model_argument.h"
#include "network/errors.h"
#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/full_car_port_model.h"

namespace hisnet::cli {

namespace {

struct FullCarOptions {
  std::string network = "benchmark";
  std::vector<std::string> set;
  std::string vehicle;
  std::string layout = "both";
  bool json = false;
};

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

void run_full_car(const FullCarOptions& o) {
  const NetworkModelArgument network = model_for_network_argument(o.network);
  const runtime::NetworkModel& model = network.model;
  if (model.is_port_model()) {
    throw ValueError("--network " + o.network +
                     ": a port model (a design elsewhere in the pipeline) has no full-car form "
                     "yet; the full car takes a network at the accumulator branches");
  }
  const ModelSettings settings = read_model_settings(o.vehicle, o.set);
  if (network.netlist) check_netlist_values(*network.netlist, settings.element_values);
  const runtime::VehicleParameters& v = settings.vehicle;
  const runtime::FullCarParameters p = runtime::FullCarParameters::with_front_axle(v);
  const runtime::BranchOperator G = model.branch(model.bind(v, settings.element_values));
  std::vector<LayoutFigures> rows;
  if (o.layout != "per-axle") {
    rows.push_back(figures_of("cross-axle", p, runtime::cross_axle_pipelines(v.R_u, v.R_l, G)));
  }
  if (o.layout != "cross-axle") {
    rows.push_back(figures_of("per-axle", p, runtime::per_axle_pipelines(v.R_u, v.R_l, G)));
  }

  if (o.json) {
    nlohmann::ordered_json layouts = nlohmann::ordered_json::array();
    for (const LayoutFigures& f : rows) {
      nlohmann::ordered_json j{{"layout", f.layout},
                               {"states", f.states},
                               {"stable", f.stable},
                               {"roll_stiffness_Nm_per_rad", f.roll},
                               {"pitch_stiffness_Nm_per_rad", f.pitch},
                               {"warp_stiffness_N_per_m", f.warp}};
      if (!f.stable) j["unstable_reason"] = f.why;
      layouts.push_back(j);
    }
    std::cout << nlohmann::ordered_json{{"network", model.expr()},
                                        {"front_axle", "the half-car (docs/MODEL.md §2.1)"},
                                        {"m_s", p.m_s},
                                        {"a", p.a},
                                        {"b", p.b},
                                        {"layouts", layouts}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << fmt::format(
      "full car (docs/MODEL.md §2.1): {} ({}) at the accumulator branches; m_s = {:.1f} kg, a = "
      "{:.3f} m, b = {:.3f} m, the front axle the half-car\n\n",
      model.id(), model.expr(), p.m_s, p.a, p.b);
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
      "layouts: state size, stability, static roll, pitch and warp stiffness");
  add_model_options(*cmd, o->network, o->set, o->vehicle);
  cmd->add_option("--layout", o->layout, "which HIS layouts to build")
      ->check(CLI::IsMember({"both", "cross-axle", "per-axle"}))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON (full-precision numbers)");
  cmd->callback([o]() { run_full_car(*o); });
}

}  // namespace hisnet::cli
