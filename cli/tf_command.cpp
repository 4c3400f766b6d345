#include "cli/tf_command.h"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/bode_grid.h"
#include "cli/host_placement.h"
#include "cli/model_settings.h"
#include "cli/network_input.h"
#include "cli/network_model_argument.h"
#include "cli/strict_numbers.h"
#include "cli/tf_closed_form.h"
#include "network/errors.h"
#include "runtime/errors.h"

namespace hisnet::cli {

namespace {

struct TfOptions {
  std::string network = "R";
  std::vector<std::string> set;
  std::string vehicle;
  std::string input = "z_rR";
  std::string output = "F_R";
  std::string eval;
  std::string bode;
  bool json = false;
  HostPlacement placement;
};

using ValueAt = std::function<std::complex<double>(std::complex<double>)>;
using ResponseOn = std::function<std::vector<std::complex<double>>(const std::vector<double>&)>;

// --eval or --bode of one transfer function, whichever model computes it: value(s) at one point,
// response(f) on the log grid (Hz). Prints text, or completes j and prints it as JSON.
void print_values(const TfOptions& o, nlohmann::ordered_json j, const ValueAt& value,
                  const ResponseOn& response) {
  if (!o.eval.empty()) {
    const std::complex<double> s = parse_complex(o.eval);
    const auto v = value(s);
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
      throw SingularNetworkError("s = " + o.eval + " is a pole of " + o.output + "/" + o.input);
    }
    j["value"] = {v.real(), v.imag()};
    if (!o.json) {
      std::cout << fmt::format("{}/{} at s = {}: {:.10g} {} {:.10g}j\n", o.output, o.input, o.eval,
                               v.real(), v.imag() < 0 ? "-" : "+", std::abs(v.imag()));
      return;
    }
  } else {
    const BodeGrid g = BodeGrid::parse(o.bode);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    if (!o.json) std::cout << "# f_Hz magnitude phase_deg (" << o.output << "/" << o.input << ")\n";
    const std::vector<double> grid = g.frequencies();
    const std::vector<std::complex<double>> values = response(grid);
    for (size_t k = 0; k < grid.size(); ++k) {
      const double f = grid[k];
      const std::complex<double> v = values[k];
      const double mag = std::abs(v), ph = std::arg(v) * 180.0 / M_PI;
      rows.push_back({f, mag, ph});
      if (!o.json) std::cout << fmt::format("{:.6g} {:.10g} {:.6f}\n", f, mag, ph);
    }
    j["bode"] = rows;
    if (!o.json) return;
  }
  std::cout << j.dump(2) << "\n";
}

// A port model (--host) has no closed-form coefficients: its value at s and its frequency
// response come from the direct Laplace-domain solve of its port operators.
void run_port_model_tf(const TfOptions& o, const NetworkModelArgument& network, int out, int in) {
  const runtime::NetworkModel& model = network.model;
  if (o.eval.empty() && o.bode.empty()) {
    throw ValueError("--host " + o.placement.host +
                     ": closed-form coefficients exist only for the accumulator-inlet branch path; "
                     "ask for values with --eval s or --bode FMIN:FMAX:N");
  }
  const ModelSettings settings = read_model_settings(o.vehicle, o.set);
  if (network.netlist) check_netlist_values(*network.netlist, settings.element_values);
  const auto bound = model.bind(settings.vehicle, settings.element_values);
  const ValueAt at = [&](std::complex<double> s) {
    return model.frequency_response(settings.vehicle, bound, s)(out, in);
  };
  const ResponseOn on_grid = [&](const std::vector<double>& grid) {
    std::vector<std::complex<double>> values;
    values.reserve(grid.size());
    for (const double f : grid) values.push_back(at({0.0, 2.0 * M_PI * f}));
    return values;
  };
  print_values(o,
               {{"network", model.expr()},
                {"host", o.placement.host},
                {"input", o.input},
                {"output", o.output}},
               at, on_grid);
}

void run_tf(const TfOptions& o) {
  const int out = runtime::transfer_output_index(o.output);
  const int in = runtime::transfer_input_index(o.input);
  if (!o.eval.empty() && !o.bode.empty())
    throw ValueError("give either --eval or --bode, not both");
  const NetworkModelArgument network = model_for_placement(o.network, o.placement);
  const runtime::NetworkModel& model = network.model;
  if (model.is_port_model()) {
    run_port_model_tf(o, network, out, in);
    return;
  }
  if (o.eval.empty() && o.bode.empty()) {
    print_closed_form(network, o.output, o.input, out, in, o.json);
    return;
  }
  const ModelSettings settings = read_model_settings(o.vehicle, o.set);
  if (network.netlist) check_netlist_values(*network.netlist, settings.element_values);
  const auto bound = model.bind(settings.vehicle, settings.element_values);
  const runtime::TransferMatrix tm = model.transfer_matrix(settings.vehicle, bound);
  const auto& num = tm.num[static_cast<size_t>(out)][static_cast<size_t>(in)];
  print_values(
      o,
      {{"network", model.expr()},
       {"input", o.input},
       {"output", o.output},
       {"num", num},
       {"den", tm.den}},
      [&](std::complex<double> s) { return tm.evaluate(out, in, s); },
      [&](const std::vector<double>& grid) { return tm.frequency_response(out, in, grid); });
}

}  // namespace

void add_tf_command(CLI::App& app) {
  auto o = std::make_shared<TfOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tf",
      "A half-car transfer function (docs/MODEL.md §2): closed form, value at s, or Bode data");
  add_model_options(*cmd, o->network, o->set, o->vehicle);
  add_host_placement_options(*cmd, o->placement);
  cmd->add_option("--input", o->input, "z_rL, z_rR or M_x")->capture_default_str();
  cmd->add_option("--output", o->output, "z_s theta zdd_s Delta_L Delta_R F_L F_R F_tL F_tR")
      ->capture_default_str();
  cmd->add_option("--eval", o->eval, "evaluate at complex s, e.g. 0+9.42j");
  cmd->add_option("--bode", o->bode, "frequency response FMIN:FMAX:N (Hz, log-spaced)");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o]() { run_tf(*o); });
}

}  // namespace hisnet::cli
