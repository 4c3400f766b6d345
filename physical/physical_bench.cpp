// Micro-benchmark of one physical cost evaluation (bump 3 s + fishhook 8 s) and the accuracy
// of the stage's solver settings against a tight reference solve. Prints JSON (not a test).
// Usage: physical_bench [repeats] [rtol] [atol_factor] [max_order]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "physical/orifice_fit.h"
#include "physical/physical_cost.h"

using namespace hisnet;
using namespace hisnet::physical;

namespace {

BranchDesign n17(const PhysicalParameters& p) {
  BranchDesign b;
  b.network = parse_sp_network("C | (R + I)");
  BranchPart o{PartKind::kOrifice, p.orifice(0.0053), {}, {}};
  BranchPart pipe{PartKind::kPipe, {}, PipeParameters{0.016, 0.64, 0.0}, {}};
  BranchPart dev{PartKind::kDualSpringDevice, {}, {}, {}};
  dev.device.piston_area = 0.00995;
  dev.device.spring_rate_1 = dev.device.spring_rate_2 = 1.0e4;
  b.parts = {{"R", o}, {"I", pipe}, {"C", dev}};
  return b;
}

struct Timed {
  PhysicalCostResult r;
  double cpu_ms, wall_ms;
};

Timed time_it(const PhysicalCostEvaluator& ev, const PhysicalParameters& p, const BranchDesign& b,
              int repeats) {
  Timed t{};
  const auto w0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (int i = 0; i < repeats; ++i) t.r = ev.evaluate(p, b, "bench");
  t.cpu_ms = 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / repeats;
  t.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count() /
      repeats;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 10;
  PhysicalCostOptions co;
  if (argc > 2) co.solver.rtol = std::atof(argv[2]);
  if (argc > 3) co.solver.atol_factor = std::atof(argv[3]);
  if (argc > 4) co.solver.max_order = std::atoi(argv[4]);
  const auto vehicle = runtime::VehicleParameters::defaults();
  const BenchmarkSizing s = size_physical_benchmark(vehicle, PhysicalParameters{}, co);
  PhysicalCostOptions ref = co;
  ref.solver.rtol = 1e-8;
  ref.solver.atol_factor = 1e-2;
  ref.solver.max_total_steps = 100000000;
  const PhysicalCostEvaluator ev(vehicle, co), ev_ref(vehicle, ref);
  std::printf("{");
  const char* sep = "";
  for (const auto& [name, branch] : {std::pair<std::string, BranchDesign>{"benchmark", s.branch},
                                     {"realised_N17", n17(s.params)}}) {
    const Timed t = time_it(ev, s.params, branch, repeats);
    const PhysicalCostResult r_ref = ev_ref.evaluate(s.params, branch, "reference");
    std::printf(
        "%s\"%s\": {\"cpu_ms_per_cost_evaluation\": %.2f, \"wall_ms_per_cost_evaluation\": %.2f, "
        "\"J\": %.6f, \"J_reference\": %.6f, \"J_rel_error\": %.2e, \"peak_roll\": %.8f, "
        "\"peak_roll_rel_error\": %.2e, \"steps\": %ld, \"rhs\": %ld, \"jacobians\": %ld, "
        "\"reference_steps\": %ld, \"ok\": %s}",
        sep, name.c_str(), t.cpu_ms, t.wall_ms, t.r.J, r_ref.J, t.r.J / r_ref.J - 1.0,
        t.r.peak_roll, t.r.peak_roll / r_ref.peak_roll - 1.0,
        t.r.bump_stats.steps + t.r.fishhook_stats.steps,
        t.r.bump_stats.rhs_evaluations + t.r.fishhook_stats.rhs_evaluations,
        t.r.bump_stats.jacobian_evaluations + t.r.fishhook_stats.jacobian_evaluations,
        r_ref.bump_stats.steps + r_ref.fishhook_stats.steps, t.r.ok ? "true" : "false");
    sep = ", ";
  }
  std::printf("}\n");
  return 0;
}
