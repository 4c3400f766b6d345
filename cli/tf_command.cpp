#include "cli/tf_command.h"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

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

struct BodeGrid {
  double fmin, fmax;
  int n;
};

BodeGrid parse_bode(const std::string& text) {
  const auto a = text.find(':'), b = text.rfind(':');
  const auto bad = [&](const std::string& why) {
    return ValueError("--bode " + text + ": " + why + "; expected FMIN:FMAX:N, e.g. 0.1:100:200");
  };
  if (a == std::string::npos || a == b) throw bad("missing ':'");
  BodeGrid g{};
  const auto fmin = parse_decimal(text.substr(0, a));
  const auto fmax = parse_decimal(text.substr(a + 1, b - a - 1));
  if (!fmin || !fmax) throw bad("FMIN and FMAX must be finite decimal numbers (Hz)");
  g.fmin = *fmin;
  g.fmax = *fmax;
  if (!(g.fmin > 0) || !(g.fmax > g.fmin)) throw bad("need 0 < FMIN < FMAX (Hz)");
  // Every pole the coupled element ranges allow (docs/MODEL.md §4.1) lies between
  // 1/(R_max C_max) = 1e-12 rad/s and R_max/I_min = 1e16 rad/s; two decades beyond, the response
  // is its static or high-frequency limit, and a frequency there is a typing slip.
  constexpr double lowest_hz = 1e-15, highest_hz = 1e18;
  if (g.fmin < lowest_hz || g.fmax > highest_hz) {
    throw bad(
        "frequencies must lie in [1e-15, 1e18] Hz, which brackets every pole the element "
        "ranges of docs/MODEL.md 4.1 allow");
  }
  const auto n = parse_signed(text.substr(b + 1));
  if (!n || *n < 2 || *n > 100000) {
    throw bad("N = '" + text.substr(b + 1) + "' must be an integer in [2, 100000]");
  }
  g.n = static_cast<int>(*n);
  return g;
}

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
    const BodeGrid g = parse_bode(o.bode);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    if (!o.json) std::cout << "# f_Hz magnitude phase_deg (" << o.output << "/" << o.input << ")\n";
    const std::vector<double> grid = runtime::log_frequency_grid(g.fmin, g.fmax, g.n);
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
