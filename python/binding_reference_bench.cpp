// The C++ side of the Python binding benchmark (bench/python_binding_bench.py,
// docs/BENCHMARKS.md "Python binding"): the calls hisnet.Model makes, timed without Python.
// Prints one JSON object: per case the median over repetitions of the per-call seconds.
#include <algorithm>
#include <chrono>
#include <complex>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "python/bound_model.h"

namespace {

using Clock = std::chrono::steady_clock;

// Median over `repeats` blocks of `calls` calls of f, per call (s).
template <class F>
double median_per_call(int repeats, int calls, F&& f) {
  std::vector<double> per_call;
  for (int r = 0; r < repeats; ++r) {
    const auto t = Clock::now();
    for (int k = 0; k < calls; ++k) f();
    per_call.push_back(std::chrono::duration<double>(Clock::now() - t).count() / calls);
  }
  std::nth_element(per_call.begin(), per_call.begin() + repeats / 2, per_call.end());
  return per_call[static_cast<std::size_t>(repeats / 2)];
}

}  // namespace

int main() {
  using hisnet::python::BoundModel;
  const std::vector<std::string> options{"--network", "N17", "--set", "R=1e8,I=1e5,C=2e-10"};
  const BoundModel model(options);
  volatile double sink = 0;
  nlohmann::ordered_json out;
  out["model"] = median_per_call(15, 20, [&] { sink = sink + BoundModel(options).bound()[0]; });
  out["tf"] = median_per_call(15, 20000, [&] { sink = sink + model.tf({0.0, 9.42}, 6, 1).real(); });
  std::vector<std::complex<double>> s(1000), h(1000);
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = {0.0, 0.1 * static_cast<double>(k + 1)};
  out["tf_1000"] = median_per_call(15, 50, [&] {
    model.tf(s.data(), h.data(), s.size(), 6, 1);
    sink = sink + h[0].real();
  });
  // Model.ss() returns the poles and the verdict too.
  out["ss"] = median_per_call(15, 2000, [&] {
    const hisnet::runtime::StateSpace ss = model.state_space();
    const Eigen::VectorXcd p = hisnet::runtime::poles(ss);
    sink = sink + ss.A(0, 0) + static_cast<double>(hisnet::runtime::stability(p));
  });
  out["simulate_bump"] = median_per_call(41, 20, [&] {
    sink = sink + model.simulate({"--scenario", "bump"})->result.time.size();
  });
  std::cout << out.dump(2) << "\n";
  return 0;
}
