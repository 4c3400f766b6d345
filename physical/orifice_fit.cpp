#include "physical/orifice_fit.h"

#include <algorithm>
#include <cmath>

#include "physical/components/orifice.h"
#include "physical/simulation.h"
#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/simulator.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/his_geometry.h"

namespace hisnet::physical {
namespace {

constexpr int kFitSamples = 201;

// Least-squares slope through the origin of dp(Q) sampled on [0, Q_max].
template <class F>
double sampled_slope(double flow_max, F&& dp) {
  double num = 0.0, den = 0.0;
  for (int i = 0; i < kFitSamples; ++i) {
    const double q = flow_max * i / (kFitSamples - 1);
    num += q * dp(q);
    den += q * q;
  }
  return num / den;
}

struct LinearFlows {
  double branch = 0.0, upper = 0.0, lower = 0.0;
};

// Peak flows of the linear network benchmark over the bump (rates by central differences of
// the sampled strut compressions).
LinearFlows linear_benchmark_flows(const runtime::VehicleParameters& v,
                                   const runtime::BumpOptions& bump) {
  using namespace runtime;
  const StateSpace ss = half_car_state_space(v, benchmark_branch(v), benchmark_branch(v));
  const double h = 1e-3;
  const SimulationResult r = simulate(ss, Bump(bump).input_history(h));
  const HisGeometry g = his_geometry(v);
  LinearFlows f;
  const Eigen::Index n = r.outputs.rows();
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double vL =
        (r.outputs(k + 1, half_car::kDeltaL) - r.outputs(k - 1, half_car::kDeltaL)) / (2 * h);
    const double vR =
        (r.outputs(k + 1, half_car::kDeltaR) - r.outputs(k - 1, half_car::kDeltaR)) / (2 * h);
    const Eigen::Vector2d vel(vL, vR);
    f.branch = std::max({f.branch, std::abs(g.a_A.dot(vel)), std::abs(g.a_B.dot(vel))});
    f.upper = std::max({f.upper, g.A_u * std::abs(vL), g.A_u * std::abs(vR)});
    f.lower = std::max({f.lower, g.A_l * std::abs(vL), g.A_l * std::abs(vR)});
  }
  return f;
}

}  // namespace

nlohmann::json OrificeFit::to_json() const {
  return {{"name", name},
          {"description", description},
          {"target_resistance", {{"value", target_resistance}, {"unit", "Pa s/m^3"}}},
          {"flow_max", {{"value", flow_max}, {"unit", "m^3/s"}}},
          {"diameter", {{"value", diameter}, {"unit", "m"}}},
          {"discharge_coefficient", discharge_coefficient},
          {"sampled_fit_resistance", {{"value", sampled_fit_resistance}, {"unit", "Pa s/m^3"}}},
          {"full_law_fit_resistance", {{"value", full_law_fit_resistance}, {"unit", "Pa s/m^3"}}},
          {"zero_flow_tangent_resistance",
           {{"value", zero_flow_tangent_resistance}, {"unit", "Pa s/m^3"}}}};
}

OrificeFit fit_orifice(const std::string& name, const std::string& description, double resistance,
                       double flow_max, const PhysicalParameters& params) {
  OrificeFit f;
  f.name = name;
  f.description = description;
  f.target_resistance = resistance;
  f.flow_max = flow_max;
  f.discharge_coefficient = params.discharge_coefficient;
  f.diameter = orifice_diameter_for_resistance(resistance, params.discharge_coefficient,
                                               params.fluid.density, flow_max);
  const Orifice o(params.orifice(f.diameter), params.fluid, name);
  f.sampled_fit_resistance =
      sampled_slope(flow_max, [&](double q) { return o.turbulent_pressure_drop(q); });
  f.full_law_fit_resistance = sampled_slope(flow_max, [&](double q) { return o.pressure_drop(q); });
  f.zero_flow_tangent_resistance = o.tangent_resistance(0.0);
  return f;
}

PlotFiles write_fit_plot(const OrificeFit& fit, const PhysicalParameters& params,
                         const std::filesystem::path& dir) {
  const Orifice o(params.orifice(fit.diameter), params.fluid, fit.name);
  PlotSeries full{"orifice law (laminar zone + turbulent), d_o = " +
                      runtime::format_number(std::round(fit.diameter * 1e5) / 100.0) + " mm",
                  {},
                  {},
                  "lines"};
  PlotSeries turb{"turbulent law rho Q^2/(2 C_d^2 A_o^2)", {}, {}, "lines"};
  PlotSeries line{"least-squares line R_eq Q, R_eq = " +
                      runtime::format_number(fit.target_resistance) + " Pa s/m^3",
                  {},
                  {},
                  "lines"};
  for (int i = 0; i <= 100; ++i) {
    const double q = fit.flow_max * i / 100.0;
    full.x.push_back(q * 1e3);
    full.y.push_back(o.pressure_drop(q) * 1e-3);
    turb.x.push_back(q * 1e3);
    turb.y.push_back(o.turbulent_pressure_drop(q) * 1e-3);
    line.x.push_back(q * 1e3);
    line.y.push_back(fit.target_resistance * q * 1e-3);
  }
  PlotSeries curve{
      "R_eq(d_o) at Q_max = " + std::to_string(fit.flow_max * 1e3).substr(0, 5) + " L/s",
      {},
      {},
      "lines"};
  for (int i = 0; i <= 100; ++i) {
    const double d = fit.diameter * std::pow(4.0, (i - 50) / 50.0);
    curve.x.push_back(d * 1e3);
    curve.y.push_back(equivalent_linear_resistance(d, params.discharge_coefficient,
                                                   params.fluid.density, fit.flow_max));
  }
  PlotSeries chosen{"fitted diameter", {fit.diameter * 1e3}, {fit.target_resistance}, "points"};
  PlotPanel a{"(a) " + fit.description + ", 0 <= Q <= Q_max",
              "flow Q (L/s)",
              "pressure drop (kPa)",
              {full, turb, line}};
  PlotPanel b{"(b) equivalent linear resistance vs orifice diameter",
              "orifice diameter (mm)",
              "R_eq (Pa s/m^3)",
              {curve, chosen}};
  b.log_y = true;
  return write_plot(dir, "orifice_fit_" + fit.name, "Orifice fit " + fit.name, {a, b});
}

BranchDesign benchmark_branch_design(double d_a, const PhysicalParameters& params) {
  BranchDesign b;
  b.network = SpNetwork::element("R_a");
  BranchPart part;
  part.kind = PartKind::kOrifice;
  part.orifice = params.orifice(d_a);
  b.parts["R_a"] = part;
  return b;
}

BenchmarkSizing size_physical_benchmark(const runtime::VehicleParameters& vehicle,
                                        const PhysicalParameters& params,
                                        const PhysicalCostOptions& options, int max_iterations,
                                        double tolerance) {
  vehicle.validate();
  params.validate();
  if (max_iterations < 1)
    throw runtime::OptionError("fit max_iterations = " + std::to_string(max_iterations) +
                               " is out of range [1, inf)");
  const bool valves = params.valve_model == ValveModel::kOrifice;
  BenchmarkSizing s;
  s.params = params;
  LinearFlows q = linear_benchmark_flows(vehicle, options.bump);
  const BumpExcitation bump(options.bump);
  RunOptions ro;
  ro.solver = options.solver;
  ro.trace = false;
  auto fit_all = [&](const LinearFlows& flows) {
    s.accumulator_inlet =
        fit_orifice("d_a", "accumulator-inlet orifice", vehicle.R_a, flows.branch, params);
    if (valves) {
      s.upper_valve = fit_orifice("d_u", "damper valve at the upper chambers", vehicle.R_u,
                                  flows.upper, params);
      s.lower_valve = fit_orifice("d_l", "damper valve at the lower chambers", vehicle.R_l,
                                  flows.lower, params);
      s.params.upper_valve_diameter = s.upper_valve.diameter;
      s.params.lower_valve_diameter = s.lower_valve.diameter;
    }
    s.branch = benchmark_branch_design(s.accumulator_inlet.diameter, s.params);
  };
  fit_all(q);
  s.branch_flow_history.push_back(q.branch);
  for (int it = 0; it < max_iterations; ++it) {
    const PhysicalHisModel model(vehicle, s.params, s.branch);
    const RunResult r = simulate(model, bump, ro, "physical benchmark sizing, bump");
    const LinearFlows next{std::max(r.peak_abs[kOutQbA], r.peak_abs[kOutQbB]),
                           std::max(r.peak_abs[kOutQA1], r.peak_abs[kOutQB2]),
                           std::max(r.peak_abs[kOutQA2], r.peak_abs[kOutQB1])};
    auto change = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-30); };
    double worst = change(next.branch, q.branch);
    if (valves) worst = std::max({worst, change(next.upper, q.upper), change(next.lower, q.lower)});
    q = next;
    fit_all(q);
    s.branch_flow_history.push_back(q.branch);
    s.iterations = it + 1;
    if (worst < tolerance) {
      s.converged = true;
      break;
    }
  }
  return s;
}

}  // namespace hisnet::physical
