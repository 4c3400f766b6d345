// Lists the checked-in models, binds values and prints |F_R/z_rR| of the benchmark and of
// N17 = C | (R + I) at a few frequencies: the runtime API a user links (find_package(hisnet)).
#include <cmath>
#include <cstdio>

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
  std::printf("f_Hz |F_R/z_rR| benchmark, N17 (N/m)\n");
  for (double f : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
    const std::complex<double> s(0.0, 2 * M_PI * f);
    std::printf("%5.1f %12.1f %12.1f\n", f, std::abs(tb.evaluate(out, in, s)),
                std::abs(tn.evaluate(out, in, s)));
  }
  const auto poles = hisnet::runtime::poles(
      n17.state_space(vehicle, n17.bind(vehicle, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}})));
  std::printf("N17 has %d poles; stable: %s\n", static_cast<int>(poles.size()),
              hisnet::runtime::is_stable(n17.state_space(
                  vehicle, n17.bind(vehicle, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}})))
                  ? "yes"
                  : "no");
  return 0;
}
