// Lists the checked-in models, binds values and prints |F_R/z_rR| of the benchmark and of
// N17 = C | (R + I) at a few frequencies: the runtime API a user links (find_package(hisnet)).
#include <cmath>
#include <cstdio>
#include <vector>

#include "runtime/models/network_model.h"

int main() {
  using hisnet::runtime::NetworkModel;
  const auto vehicle = hisnet::runtime::VehicleParameters::defaults();
  for (const auto& m : NetworkModel::builtin())
    std::printf("%s: %s\n", m.id().c_str(), m.expr().c_str());
  const NetworkModel bench = NetworkModel::find_builtin("benchmark");
  const NetworkModel n17 = NetworkModel::find_builtin("N17");
  const auto tb = bench.transfer_matrix(vehicle, bench.bind(vehicle, {}));
  const auto tn =
      n17.transfer_matrix(vehicle, n17.bind(vehicle, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}}));
  const int out = hisnet::runtime::transfer_output_index("F_R");
  const int in = hisnet::runtime::transfer_input_index("z_rR");
  // Frequency responses over a log-spaced grid, 0.5 Hz to 20 Hz.
  const std::vector<double> grid = hisnet::runtime::log_frequency_grid(0.5, 20.0, 6);
  const auto hb = tb.frequency_response(out, in, grid);
  const auto hn = tn.frequency_response(out, in, grid);
  std::printf("f_Hz |F_R/z_rR| benchmark, N17 (N/m)\n");
  for (size_t k = 0; k < grid.size(); ++k) {
    std::printf("%6.2f %12.1f %12.1f\n", grid[k], std::abs(hb[k]), std::abs(hn[k]));
  }
  // The state space from the generated closed form; reuse `ss` across bindings (no allocation).
  hisnet::runtime::StateSpace ss;
  n17.state_space(vehicle, n17.bind(vehicle, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}}), ss);
  const auto poles = hisnet::runtime::poles(ss);
  std::printf("N17 has %d states and %d poles; stable: %s\n", static_cast<int>(ss.num_states()),
              static_cast<int>(poles.size()), hisnet::runtime::is_stable(ss) ? "yes" : "no");
  return 0;
}
