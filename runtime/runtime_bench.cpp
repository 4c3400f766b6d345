// runtime_bench: median wall time of one optimiser cost evaluation (bump 3 s + fishhook 8 s at
// h = 1 ms, docs/MODEL.md §5) for the benchmark and for an N17 candidate, and of one design
// evaluation (state space + cost) of the N17 accumulator-inlet problem by the branch path and by
// the general port-operator path (issue 13), and what the poles' balancing (issue 12) adds to a
// design evaluation: poles() (balanced) against Eigen's eigenvalues of the unbalanced A, and
// the balancing alone. Prints JSON on stdout.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "runtime/numerics/balancing.h"
#include "runtime/numerics/discretisation.h"
#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/half_car_port_model.h"
#include "runtime/vehicle/parameters.h"
#include "runtime/vehicle/port_split.h"

namespace {

using hisnet::runtime::StateSpace;

struct Timing {
  double median_ms;
  double min_ms;
};

// Many short runs (a few calls each), so a run is rarely preempted on a shared machine; the
// median is the headline figure and the minimum shows the uncontended cost.
template <class F>
Timing time_ms(F&& f, int repeats, int inner) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < inner; ++i) f();
    const auto t1 = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count() / inner);
  }
  std::sort(times.begin(), times.end());
  return {times[times.size() / 2], times.front()};
}

}  // namespace

int main() {
  namespace rt = hisnet::runtime;
  const rt::VehicleParameters p = rt::VehicleParameters::defaults();
  const rt::BranchOperator bench = rt::benchmark_branch(p);
  // N17: Z_N = (R + I s)/(I C s^2 + R C s + 1), R 1e8, I 1e6, C 1e-11 (docs/MODEL.md §3.4, §7).
  const double R = 1e8, I = 1e6, C = 1e-11;
  const rt::BranchOperator n17 =
      rt::branch_from_network_impedance({R, I}, {1.0, R * C, I * C}, p.C_A);
  const StateSpace ss_bench = rt::half_car_state_space(p, bench, bench);
  const StateSpace ss_n17 = rt::half_car_state_space(p, n17, n17);

  const auto t_setup0 = std::chrono::steady_clock::now();
  const rt::CostEvaluator evaluator(p);
  const auto t_setup1 = std::chrono::steady_clock::now();
  rt::CostWorkspace workspace;
  volatile double sink = 0.0;
  const int repeats = 301, inner = 3;
  const Timing bench_t =
      time_ms([&] { sink = sink + evaluator.evaluate(ss_bench, workspace).J; }, repeats, inner);
  const Timing n17_t =
      time_ms([&] { sink = sink + evaluator.evaluate(ss_n17, workspace).J; }, repeats, inner);
  const Timing disc_t = time_ms(
      [&] {
        sink =
            sink + rt::discretise(ss_bench, 1e-3, rt::HoldOrder::kCubicHermite, {1, 2}).Phi(0, 0);
      },
      repeats, inner);
  const Timing model_t =
      time_ms([&] { sink = sink + rt::half_car_state_space(p, n17, n17).A(0, 0); }, repeats, inner);
  // One design evaluation of the N17 accumulator-inlet problem: build the state space into a
  // reused object, then the cost. Branch path: G -> half_car_state_space; general path: G -> the
  // two pipelines' port operators -> half_car_port_state_space (same model, same states).
  StateSpace ss_eval;
  const Timing branch_eval_t = time_ms(
      [&] {
        rt::half_car_state_space(p, n17, n17, ss_eval);
        sink = sink + evaluator.evaluate(ss_eval, workspace).J;
      },
      repeats, inner);
  std::vector<rt::PortOperator> pipelines;
  const Timing port_eval_t = time_ms(
      [&] {
        pipelines = {rt::port_operator_from_branch(p, n17, 'A'),
                     rt::port_operator_from_branch(p, n17, 'B')};
        rt::half_car_port_state_space(p, pipelines, ss_eval);
        sink = sink + evaluator.evaluate(ss_eval, workspace).J;
      },
      repeats, inner);
  const Timing port_model_t = time_ms(
      [&] {
        pipelines = {rt::port_operator_from_branch(p, n17, 'A'),
                     rt::port_operator_from_branch(p, n17, 'B')};
        rt::half_car_port_state_space(p, pipelines, ss_eval);
        sink = sink + ss_eval.A(0, 0);
      },
      repeats, inner);
  // The poles of N17's 12 x 12 A: with the balancing (what every evaluation pays), without it,
  // and the balancing alone.
  const Timing poles_t = time_ms([&] { sink = sink + rt::poles(ss_n17)(0).real(); }, repeats, 30);
  const Timing unbalanced_t = time_ms(
      [&] {
        Eigen::EigenSolver<Eigen::MatrixXd> solver(ss_n17.A, false);
        sink = sink + solver.eigenvalues()(0).real();
      },
      repeats, 30);
  const Timing balancing_t =
      time_ms([&] { sink = sink + rt::balanced(ss_n17.A)(0, 0); }, repeats, 30);
  const double J_n17_branch = evaluator.evaluate(ss_n17, workspace).J;
  const double J_n17_port = evaluator.evaluate(ss_eval, workspace).J;
  const rt::CostResult r = evaluator.evaluate(ss_bench, workspace);
  std::printf(
      "{\"cost_evaluation_ms\": %.4f, \"cost_evaluation_min_ms\": %.4f, "
      "\"cost_evaluation_n17_ms\": %.4f, \"cost_evaluation_n17_min_ms\": %.4f, "
      "\"discretisation_ms\": %.4f, \"state_space_build_ms\": %.4f, "
      "\"evaluator_setup_ms\": %.3f, \"states_benchmark\": %ld, \"states_n17\": %ld, "
      "\"J_benchmark_N\": %.6f, \"peak_roll_benchmark_rad\": %.8f, \"repeats\": %d, "
      "\"design_evaluation_n17_branch_ms\": %.4f, \"design_evaluation_n17_port_ms\": %.4f, "
      "\"port_over_branch\": %.3f, \"port_state_space_build_ms\": %.4f, "
      "\"J_n17_branch_N\": %.9f, \"J_n17_port_N\": %.9f, \"poles_n17_ms\": %.5f, "
      "\"eigenvalues_unbalanced_n17_ms\": %.5f, \"balancing_n17_ms\": %.5f, "
      "\"balancing_share_of_design_evaluation\": %.5f}\n",
      bench_t.median_ms, bench_t.min_ms, n17_t.median_ms, n17_t.min_ms, disc_t.median_ms,
      model_t.median_ms, std::chrono::duration<double, std::milli>(t_setup1 - t_setup0).count(),
      static_cast<long>(ss_bench.num_states()), static_cast<long>(ss_n17.num_states()), r.J,
      r.peak_roll, repeats, branch_eval_t.median_ms, port_eval_t.median_ms,
      port_eval_t.median_ms / branch_eval_t.median_ms, port_model_t.median_ms, J_n17_branch,
      J_n17_port, poles_t.median_ms, unbalanced_t.median_ms, balancing_t.median_ms,
      balancing_t.median_ms / branch_eval_t.median_ms);
  return 0;
}
