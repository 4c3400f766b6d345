#include "cli/bench_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "cli/report/atomic_file.h"
#include "codegen/models/model_compiler.h"
#include "codegen/models/model_generator.h"
#include "network/netlist.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"
#include "runtime/load_cases/full_car_load_cases.h"
#include "runtime/models/network_model.h"
#include "runtime/numerics/sensitivity_discretisation.h"
#include "runtime/numerics/simulator.h"
#include "runtime/numerics/state_space_derivative.h"
#include "runtime/numerics/stationary_variance.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/optimization/full_car_design_evaluator.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/vehicle/full_car_model.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "runtime/vehicle/half_car_model.h"
#include "symbolic/full_car_state_space.h"
#include "symbolic/half_car.h"
#include "symbolic/half_car_state_space.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Median wall time of `repeat` runs of f, in seconds; each run executes f `inner` times.
double median_seconds(int repeat, int inner, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < repeat; ++r) {
    const auto a = Clock::now();
    for (int i = 0; i < inner; ++i) f();
    t.push_back(std::chrono::duration<double>(Clock::now() - a).count() / inner);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// A random connected 3-port network with 12 symbolic elements (the issue's benchmark case).
// d(state space)/dp for p = R_a, C_A, k_L, k_R of the half-car with branch G(v) in both
// pipelines, by central differences (the timing does not depend on how they were obtained).
std::vector<runtime::StateSpaceDerivative> half_car_derivatives(
    const runtime::VehicleParameters& v,
    const std::function<runtime::BranchOperator(const runtime::VehicleParameters&)>& branch) {
  std::vector<runtime::StateSpaceDerivative> out;
  for (double runtime::VehicleParameters::*field :
       {&runtime::VehicleParameters::R_a, &runtime::VehicleParameters::C_A,
        &runtime::VehicleParameters::k_L, &runtime::VehicleParameters::k_R}) {
    runtime::VehicleParameters hi = v, lo = v;
    const double delta = 1e-4 * v.*field;
    hi.*field += delta;
    lo.*field -= delta;
    const runtime::StateSpace a = runtime::half_car_state_space(hi, branch(hi), branch(hi));
    const runtime::StateSpace b = runtime::half_car_state_space(lo, branch(lo), branch(lo));
    const double s = 1.0 / (2.0 * delta);
    out.push_back(
        {s * (a.A - b.A), s * (a.B - b.B), s * (a.C - b.C), s * (a.D - b.D), s * (a.D1 - b.D1)});
  }
  return out;
}

Netlist random_three_port(std::mt19937_64& rng) {
  const char kinds[] = {'R', 'I', 'C'};
  Netlist net;
  const int nodes = 6;
  int counter = 0;
  auto add = [&](int a, int b) {
    NetlistElement e;
    e.name = std::string(1, kinds[counter % 3]) + std::to_string(counter + 1);
    ++counter;
    e.kind = kind_of_element_name(e.name);
    e.node_a = a == 0 ? "0" : "n" + std::to_string(a);
    e.node_b = b == 0 ? "0" : "n" + std::to_string(b);
    e.parameter = e.name;
    net.add_element(e);
  };
  for (int v = 1; v <= nodes; ++v) add(v - 1, v);
  add(nodes, 0);
  std::uniform_int_distribution<int> pick(0, nodes);
  while (counter < 12) {
    const int a = pick(rng), b = pick(rng);
    if (a != b) add(a, b);
  }
  for (int p = 1; p <= 3; ++p)
    net.add_port({"P" + std::to_string(p), "n" + std::to_string(2 * p), "0", 0, 0});
  net.validate();
  return net;
}

struct BenchOptions {
  std::string export_model;
  bool json = false;
  bool quick = false;
  int repeat = 7;
};

// The benchmark's state space and the two load cases' inputs at 1 ms, for the baseline scripts
// in bench/ (scipy.signal.lsim, Octave lsim) to simulate the same model on the same inputs.
void export_model(const std::string& path) {
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  const runtime::NetworkModel model = runtime::NetworkModel::find_builtin("benchmark");
  const runtime::StateSpace ss = model.state_space(v, model.bind(v, {}));
  auto matrix = [](const Eigen::MatrixXd& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
      rows.push_back(row);
    }
    return rows;
  };
  const runtime::Bump bump;
  const runtime::Fishhook fishhook;
  const double h = 1e-3;
  nlohmann::json t_bump = nlohmann::json::array(), z = nlohmann::json::array();
  for (int k = 0; k * h <= bump.options().duration + 1e-12; ++k) {
    t_bump.push_back(k * h);
    z.push_back(bump.profile(k * h));
  }
  nlohmann::json t_fish = nlohmann::json::array(), mx = nlohmann::json::array();
  for (int k = 0; k * h <= fishhook.options().duration + 1e-12; ++k) {
    t_fish.push_back(k * h);
    mx.push_back(v.m_s * v.h_r * fishhook.lateral_acceleration(k * h));
  }
  nlohmann::json j{{"A", matrix(ss.A)},
                   {"B", matrix(ss.B)},
                   {"C", matrix(ss.C)},
                   {"D", matrix(ss.D)},
                   {"inputs", ss.input_names},
                   {"outputs", ss.output_names},
                   {"bump", {{"t", t_bump}, {"z_rR", z}}},
                   {"fishhook", {{"t", t_fish}, {"M_x", mx}}}};
  report::write_file_atomically(path, j.dump() + "\n");  // UserError naming the path
  std::cerr << "wrote " << path << " (" << ss.A.rows() << " states)\n";
}

// The figures of one bench run: each is printed as it comes (unless --json) and kept for --json.
struct Figures {
  nlohmann::ordered_json j;
  bool quiet = false;
  int rep = 3;

  void note(const std::string& key, double value, const std::string& unit,
            const std::string& what) {
    j[key] = value;
    if (!quiet) std::cerr << fmt::format("{:<44} {:>12.4g} {:<3} {}\n", key, value, unit, what);
  }
};

// Issues 2 and 4: closed-form Z(s) and the symbolic TF matrix.
void bench_symbolic(Figures& f) {
  const int rep = f.rep;
  auto note = [&](auto&&... a) { f.note(a...); };
  // Issue 2: closed-form Z(s).
  const Netlist pipeline = Netlist::parse(
      "R_Au A1 nA\nR_Al A2 nA\nR_Aa nA nC\nC_A nC 0\nport A1 A1\nport A2 A2\n", "<pipeline>");
  note("impedance_benchmark_pipeline_ms",
       1e3 * median_seconds(rep, 20,
                            [&] {
                              symbolic::SymbolTable t;
                              (void)symbolic::nodal_impedance(pipeline, t);
                            }),
       "ms", "Z(s) of the benchmark pipeline (target <= 5 ms)");
  std::mt19937_64 rng(1);
  const Netlist three = random_three_port(rng);
  note("impedance_three_port_12_elements_ms",
       1e3 * median_seconds(rep, 1,
                            [&] {
                              symbolic::SymbolTable t;
                              (void)symbolic::nodal_impedance(three, t);
                            }),
       "ms", "Z(s) of a random 3-port, 12 symbolic elements (target <= 200 ms)");

  // Issue 4: symbolic TF matrix, generated evaluators, on-demand compile.
  const SpNetwork n17 = parse_sp_network("C | (R + I)");
  note("symbolic_tf_matrix_expanded_s",
       median_seconds(
           3, 1,
           [&] {
             symbolic::SymbolTable t;
             const auto g = symbolic::candidate_branch(symbolic::sp_impedance(n17, t), t);
             (void)symbolic::derive_half_car(t, g, g, symbolic::CoefficientForm::Expanded);
           }),
       "s", "fully symbolic TF matrix of N17, every coefficient expanded (target <= 2 s)");
  note("symbolic_tf_matrix_shared_s",
       median_seconds(3, 1,
                      [&] {
                        symbolic::SymbolTable t;
                        const auto g =
                            symbolic::candidate_branch(symbolic::sp_impedance(n17, t), t);
                        (void)symbolic::derive_half_car(t, g, g);
                      }),
       "s", "the same, coefficients as shared sub-expressions (what codegen lowers)");

  // Issue 17: the full car's mechanical state space in closed form (docs/MODEL.md §3.10), GiNaC's
  // DAG and the generator's straight-line program of the same derivation.
  for (const bool per_axle : {false, true}) {
    const std::string layout = per_axle ? "per_axle" : "cross_axle";
    note("full_car_state_space_ginac_" + layout + "_ms",
         1e3 * median_seconds(rep, 1,
                              [&] {
                                symbolic::SymbolTable t;
                                (void)symbolic::derive_full_car_state_space(
                                    t, per_axle ? symbolic::per_axle_star_layout()
                                                : symbolic::cross_axle_star_layout());
                              }),
         "ms", "GiNaC closed form of the full car's state space, " + layout);
    note("full_car_state_space_program_" + layout + "_ms",
         1e3 * median_seconds(
                   rep, 1,
                   [&] { (void)codegen::full_car_state_space_function(layout, per_axle, false); }),
         "ms", "the generator's program of the same (before emission), " + layout);
  }
}

// Issue 4: the generated evaluators of N17, and the GiNaC baselines of the same numbers.
void bench_evaluators(Figures& f) {
  const SpNetwork n17 = parse_sp_network("C | (R + I)");
  const int rep = f.rep;
  auto note = [&](auto&&... a) { f.note(a...); };
  auto& j = f.j;
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  const runtime::NetworkModel model = runtime::NetworkModel::find_builtin("N17");
  const auto bound = model.bind(v, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}});
  runtime::TransferMatrix tm;
  note("tf_coefficients_us",
       1e6 * median_seconds(rep, 2000, [&] { tm = model.transfer_matrix(v, bound); }), "us",
       "generated host + branch: all 27 TF entries' coefficients for one binding");
  volatile double sink = 0;
  note("tf_entry_eval_us",
       1e6 * median_seconds(rep, 200000,
                            [&] {
                              sink = sink + tm.evaluate(6, 1, {0.0, 9.42}).real();
                            }),
       "us", "one TF entry at one frequency, coefficients bound (target <= 2 us)");
  runtime::StateSpace ss;
  model.state_space(v, bound, ss);
  note("state_space_us", 1e6 * median_seconds(rep, 20000, [&] { model.state_space(v, bound, ss); }),
       "us",
       "state-space matrices of N17 (12 states) for one binding, generated closed form, output "
       "storage reused (target <= 1 us)");
  note("state_space_fresh_us",
       1e6 * median_seconds(rep, 2000, [&] { ss = model.state_space(v, bound); }), "us",
       "the same into a new StateSpace (allocates the matrices and names)");

  // Baseline: GiNaC subs/evalf of the closed form of the same entry.
  {
    symbolic::SymbolTable t;
    const auto g = symbolic::candidate_branch(symbolic::sp_impedance(n17, t), t);
    const auto tf = symbolic::derive_half_car(t, g, g);
    const GiNaC::ex num = tf.num[6][1].to_ex(t.s()).expand(), den = tf.den.to_ex(t.s()).expand();
    GiNaC::exmap m;
    const double Al = M_PI * v.D_b * v.D_b / 4, Au = M_PI * (v.D_b * v.D_b - v.D_r * v.D_r) / 4;
    for (const auto& name : symbolic::half_car_host_parameters()) {
      m[t.get(name)] = name == "A_u" ? Au : name == "A_l" ? Al : v.get(name);
    }
    m[t.get("R")] = 1e8;
    m[t.get("I")] = 1e6;
    m[t.get("C")] = 1e-10;
    m[t.get("C_A")] = v.C_A;
    m[t.s()] = GiNaC::I * 9.42;
    const double ginac = median_seconds(3, 3, [&] { (void)GiNaC::evalf((num / den).subs(m)); });
    note("ginac_subs_evalf_tf_entry_us", 1e6 * ginac, "us", "baseline: GiNaC subs + evalf");
    note("tf_entry_speedup_vs_ginac", ginac / (j["tf_coefficients_us"].get<double>() * 1e-6), "x",
         "baseline / (coefficients + one entry)");
  }

  // Baseline for the state space: GiNaC subs/evalf of the closed-form mechanical matrices
  // (symbolic/half_car_state_space.h) at the same binding's split g0, g1, g2.
  {
    symbolic::SymbolTable t;
    const auto closed = symbolic::derive_half_car_state_space(t);
    const runtime::BranchSplit split = runtime::split_branch(model.branch(bound), "N17");
    GiNaC::exmap m;
    for (const auto& name : symbolic::half_car_host_parameters()) {
      m[t.get(name)] = name == "A_u"   ? v.upper_area()
                       : name == "A_l" ? v.lower_area()
                                       : v.get(name);
    }
    const double g[3] = {split.g0, split.g1, split.g2};
    for (int X = 0; X < 2; ++X) {
      for (int k = 0; k < 3; ++k) {
        m[t.get(std::string(X == 0 ? "A_g" : "B_g") + std::to_string(k))] = g[k];
      }
    }
    const double ginac = median_seconds(3, 1, [&] {
      for (const GiNaC::matrix* mat : {&closed.A, &closed.B, &closed.C, &closed.D, &closed.D1,
                                       &closed.coupling, &closed.output}) {
        (void)GiNaC::evalf(mat->subs(m));
      }
    });
    note("ginac_subs_evalf_state_space_us", 1e6 * ginac, "us",
         "baseline: GiNaC subs + evalf of the closed-form mechanical state space");
    note("state_space_speedup_vs_ginac", ginac / (j["state_space_us"].get<double>() * 1e-6), "x",
         "baseline / generated state space (which also realises the branch remainders)");
  }
}

// On-demand compile of a network generated/ does not have, and a cache hit.
void bench_jit(Figures& f) {
  const int rep = f.rep;
  auto note = [&](auto&&... a) { f.note(a...); };
  // On-demand compile of a network that generated/ does not have, then a cache hit.
  {
    codegen::ModelCompilerOptions mc;
    const auto dir = std::filesystem::temp_directory_path() /
                     ("hisnet-bench-jit-" + std::to_string(std::random_device{}()));
    mc.jit.cache_dir = dir.string();
    const SpNetwork fresh = parse_sp_network("R1 + (I | (C + R2))");
    const auto a = Clock::now();
    (void)codegen::model_for_network(fresh, "bench", mc);
    note("jit_compile_and_load_s", std::chrono::duration<double>(Clock::now() - a).count(), "s",
         "new candidate: generate, compile, load (target <= 3 s)");
    note(
        "jit_cache_hit_ms",
        1e3 * median_seconds(rep, 1, [&] { (void)codegen::model_for_network(fresh, "bench", mc); }),
        "ms", "same candidate again, from the disk cache (target <= 10 ms)");
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
}

// Issue 5: one cost evaluation of the benchmark (bump 3 s + fishhook 8 s at 1 ms).
void bench_cost(Figures& f) {
  const int rep = f.rep;
  auto note = [&](auto&&... a) { f.note(a...); };
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  volatile double sink = 0;
  {
    const runtime::NetworkModel bench_model = runtime::NetworkModel::find_builtin("benchmark");
    const runtime::StateSpace bss = bench_model.state_space(v, bench_model.bind(v, {}));
    runtime::CostEvaluator cost(v);
    runtime::CostWorkspace workspace;
    note("cost_evaluation_ms",
         1e3 * median_seconds(rep, 50, [&] { sink = sink + cost.evaluate(bss, workspace).J; }),
         "ms", "J + peak roll of the benchmark, 11000 steps (target <= 0.5 ms)");
    const auto r = cost.evaluate(bss, workspace);
    note("benchmark_J_N", r.J, "N", "peak |F_R| over the bump (compare with bench/ baselines)");
    note("benchmark_peak_roll_deg", r.peak_roll * 180 / M_PI, "deg",
         "peak |theta| in the fishhook");
  }
}

// The exact gradient of the design cost (docs/MODEL.md §10.1) against one value-only evaluation.
void bench_gradient(Figures& f) {
  const int rep = f.rep;
  auto note = [&](auto&&... a) { f.note(a...); };
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  volatile double sink = 0;
  // The exact gradient of the design cost (docs/MODEL.md §10.1) with respect to 4 parameters
  // (R_a, C_A, k_L, k_R), default step 2 ms, against one value-only evaluation.
  {
    const optimization::DesignEvaluator evaluator(v, {});
    runtime::ChannelWorkspace cw;
    runtime::SensitivityWorkspace sw;
    const double h = evaluator.options().step;
    auto bench_branch = [](const runtime::VehicleParameters& p) {
      return runtime::benchmark_branch(p);
    };
    // N17 (12 states): Z_N = (R + I s)/(I C s^2 + R C s + 1), R 1e8, I 1e6, C 1e-11.
    auto n17_branch = [](const runtime::VehicleParameters& p) {
      const double R = 1e8, I = 1e6, C = 1e-11;
      return runtime::branch_from_network_impedance({R, I}, {1.0, R * C, I * C}, p.C_A);
    };
    for (const bool twelve : {false, true}) {
      const std::function<runtime::BranchOperator(const runtime::VehicleParameters&)> branch =
          twelve ? std::function<runtime::BranchOperator(const runtime::VehicleParameters&)>(
                       n17_branch)
                 : bench_branch;
      const runtime::StateSpace half_car = runtime::half_car_state_space(v, branch(v), branch(v));
      const std::vector<runtime::StateSpaceDerivative> d = half_car_derivatives(v, branch);
      const std::string tag = twelve ? "_n17" : "";
      const std::string what = twelve ? "N17 (12 states)" : "benchmark (8 states)";
      const double value_ms =
          1e3 * median_seconds(rep, 20, [&] { sink = sink + evaluator.evaluate(half_car, cw).J; });
      const double gradient_ms =
          1e3 * median_seconds(rep, 20, [&] {
            sink = sink + evaluator.evaluate_with_gradient(half_car, d, sw).d_J(0);
          });
      note("design_evaluate" + tag + "_ms", value_ms, "ms",
           "DesignEvaluator::evaluate, " + what + ", h = 2 ms");
      note("design_evaluate_with_gradient" + tag + "_ms", gradient_ms, "ms",
           "evaluate_with_gradient, n_p = 4, " + what);
      note("design_gradient_ratio" + tag, gradient_ms / value_ms, "x",
           "with gradient / value only (finite differences: 1 + n_p = 5x forward, 9x central)");
      // J on the ISO road (docs/MODEL.md §5.6): a Lyapunov solve for J, two with its gradient,
      // in place of the bump's run; the fishhook's run is the same.
      runtime::CostOptions road_options;
      road_options.ride = runtime::RideCase::kRoughRoad;
      road_options.norm = runtime::CostNorm::kRms;
      road_options.output = runtime::half_car::kZddS;
      const optimization::DesignEvaluator road(v, road_options);
      const runtime::TrackFilter filter = runtime::track_filter(road_options.road);
      const std::array<Eigen::Index, 2> tracks = runtime::road_inputs(half_car);
      note("road_variance" + tag + "_ms",
           1e3 * median_seconds(rep, 50,
                                [&] {
                                  sink = sink +
                                         runtime::stationary_variance(
                                             half_car, runtime::half_car::kZddS, tracks, filter);
                                }),
           "ms", "stationary variance of zdd_s on the class C road (Lyapunov), " + what);
      note("design_evaluate_road" + tag + "_ms",
           1e3 * median_seconds(rep, 20, [&] { sink = sink + road.evaluate(half_car, cw).J; }),
           "ms", "DesignEvaluator::evaluate, J = RMS zdd_s on the road, " + what);
      note("design_evaluate_road_with_gradient" + tag + "_ms",
           1e3 * median_seconds(
                     rep, 20,
                     [&] { sink = sink + road.evaluate_with_gradient(half_car, d, sw).d_J(0); }),
           "ms", "evaluate_with_gradient on the road, n_p = 4, " + what);
      const std::vector<Eigen::Index> columns{1, 2};
      for (const auto blocks :
           {runtime::SensitivityBlocks::kPerParameter, runtime::SensitivityBlocks::kStacked}) {
        const bool stacked = blocks == runtime::SensitivityBlocks::kStacked;
        note(std::string("sensitivity_discretisation_") + (stacked ? "stacked" : "per_parameter") +
                 tag + "_ms",
             1e3 * median_seconds(rep, 20,
                                  [&] {
                                    sink = sink + runtime::discretise_with_sensitivities(
                                                      half_car, d, h,
                                                      runtime::HoldOrder::kCubicHermite, columns,
                                                      blocks)
                                                      .dPhi[0](0, 0);
                                  }),
             "ms",
             std::string(stacked ? "one exponential of size (1 + n_p) n + 8"
                                 : "n_p exponentials of size 2 n + 8") +
                 ", n_p = 4, " + what);
      }
    }
  }
}

// The 7-DOF full car (docs/MODEL.md §2.1): assembling its state space and simulating a bump,
// cross-axle layout, with the benchmark branch (14 states) and N17 (18 states).
void bench_full_car(Figures& f) {
  const int rep = f.rep;
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  const runtime::FullCarParameters p = runtime::FullCarParameters::with_front_axle(v);
  const runtime::InputHistory bump =
      runtime::full_car_bump(runtime::BumpOptions{}, runtime::full_car::kFR, true, p, 2e-3);
  volatile double sink = 0;
  for (const bool n17 : {false, true}) {
    const runtime::BranchOperator G = n17 ? runtime::branch_from_network_impedance(
                                                {1e8, 1e6}, {1.0, 1e8 * 1e-11, 1e6 * 1e-11}, v.C_A)
                                          : runtime::benchmark_branch(v);
    const auto pipelines = runtime::cross_axle_pipelines(v.R_u, v.R_l, G);
    const std::string tag = n17 ? "_n17" : "";
    const std::string what = n17 ? "N17 (18 states)" : "benchmark (14 states)";
    f.note(
        "full_car_state_space" + tag + "_ms",
        1e3 * median_seconds(
                  rep, 50,
                  [&] { sink = sink + runtime::full_car_port_state_space(p, pipelines).A(0, 7); }),
        "ms", "full-car state space, cross-axle, numeric assembly, " + what);
    // The same model from the generated closed form (docs/MODEL.md §3.10), the study's path.
    f.note("full_car_state_space_generated" + tag + "_ms",
           1e3 * median_seconds(rep, 50,
                                [&] {
                                  sink = sink + runtime::full_car_state_space(
                                                    p, v.R_u, v.R_l,
                                                    runtime::FullCarStarLayout::kCrossAxle, G)
                                                    .A(0, 7);
                                }),
           "ms", "full-car state space, cross-axle, generated closed form, " + what);
    const runtime::StateSpace ss = runtime::full_car_port_state_space(p, pipelines);
    f.note("full_car_bump_simulation" + tag + "_ms",
           1e3 * median_seconds(rep, 5,
                                [&] {
                                  sink = sink + runtime::simulate(ss, bump, {2e-3, {}}).max(0);
                                }),
           "ms", "FR bump across the lane, 16 outputs, 1500 steps of 2 ms, " + what);
    // The stationary RMS of all 16 outputs on the four-wheel road, the wheelbase delay exact
    // (docs/MODEL.md §5.7): two Lyapunov solves and two exponentials of 2 n + 2.
    f.note("full_car_road_rms" + tag + "_ms",
           1e3 * median_seconds(rep, 20,
                                [&] { sink = sink + runtime::full_car_road_rms(ss, p, {})(3); }),
           "ms", "four-wheel ISO road, class C at 20 m/s, RMS of 16 outputs, " + what);
    // One cost evaluation of the full car's design study (docs/MODEL.md §5.8): the state space
    // from the branch, its poles, the bump's, the fishhook's and braking's runs and the warp.
    const optimization::FullCarDesignEvaluator design(v, {}, {});
    runtime::ChannelWorkspace ws;
    f.note("full_car_design_cost" + tag + "_ms",
           1e3 * median_seconds(rep, 20,
                                [&] {
                                  const runtime::StateSpace s = design.state_space(G);
                                  sink = sink + design.evaluate(s, runtime::poles(s), ws).J;
                                }),
           "ms",
           "full-car design cost: state space, poles, FR bump + fishhook + braking + warp, " +
               what + " (target <= 2 ms)");
  }
}

void run_bench(const BenchOptions& o) {
  if (!o.export_model.empty()) {
    export_model(o.export_model);
    return;
  }
  Figures f;
  f.quiet = o.json;
  f.rep = std::max(3, o.repeat);
  bench_symbolic(f);
  bench_evaluators(f);
  bench_jit(f);
  bench_cost(f);
  bench_gradient(f);
  bench_full_car(f);
  if (o.json) std::cout << f.j.dump(2) << "\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench", "Measure hisnet's performance figures on this machine");
  cmd->add_flag("--json", o->json, "print the figures as one JSON object");
  cmd->add_flag("--quick", o->quick, "skip the end-to-end design run");
  cmd->add_option("--export-model", o->export_model,
                  "write the benchmark state space and load-case inputs as JSON (for bench/)");
  cmd->add_option("--repeat", o->repeat, "repetitions per figure (median reported)")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  cmd->callback([o]() { run_bench(*o); });
}

}  // namespace hisnet::cli
