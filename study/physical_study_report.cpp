// The written forms of the physical study (physical_study.h): report JSON, the results table and
// the figures.
#include <cstdio>
#include <numbers>
#include <sstream>

#include "runtime/numerics/number_format.h"
#include "study/physical_study.h"

namespace hisnet::study {

using namespace physical;  // the physical evaluator's results this report shows

namespace {

using runtime::format_number;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

nlohmann::json design_json(const StageDesign& d) {
  nlohmann::json j;
  j["network"] = d.network;
  j["J"] = d.cost.J;
  j["peak_roll_deg"] = d.cost.peak_roll * kRadToDeg;
  j["feasible"] = d.feasible;
  j["parameters"] = d.design.parameters_json();
  j["flags"] = d.cost.flags;
  j["limits"] = {{"bump", d.cost.bump_limits.to_json()},
                 {"fishhook", d.cost.fishhook_limits.to_json()},
                 {"violation", d.cost.violation}};
  if (!d.cost.ok) j["error"] = d.cost.message;
  if (!d.optimisation.is_null()) j["optimisation"] = d.optimisation;
  if (!d.adjustments.empty()) j["start_adjustments"] = d.adjustments;
  return j;
}

std::string parameter_text(const PhysicalDesign& d) {
  std::string out;
  const nlohmann::json params = d.parameters_json();
  for (const auto& [name, v] : params.items()) {
    if (name.find("piston_mass") != std::string::npos ||
        name.find("travel_limit") != std::string::npos)
      continue;
    out += (out.empty() ? "" : ", ") + name + " = " + format_number(v["value"].get<double>()) +
           " " + v["unit"].get<std::string>();
  }
  return out;
}

}  // namespace

nlohmann::json PhysicalStageReport::to_json() const {
  nlohmann::json j;
  j["benchmark"] = design_json(benchmark);
  j["optimised_benchmark"] = design_json(optimised_benchmark);
  j["realised"] = design_json(realised);
  j["realised"]["improvement_vs_optimised_benchmark_pct"] = improvement_pct;
  j["realised"]["start"] = design_json(realised_start);
  j["realised"]["start"]["linear_values"] = linear_values;
  nlohmann::json lin = nlohmann::json::object();
  for (const auto& [k, v] : linearised_values(realised.design, params)) lin[k] = v;
  j["realised"]["linearised_values"] = lin;
  j["orifice_fit"] = {{"accumulator_inlet", sizing.accumulator_inlet.to_json()},
                      {"branch_flow_history", sizing.branch_flow_history},
                      {"iterations", sizing.iterations},
                      {"converged", sizing.converged}};
  if (params.valve_model == ValveModel::kOrifice) {
    j["orifice_fit"]["upper_valve"] = sizing.upper_valve.to_json();
    j["orifice_fit"]["lower_valve"] = sizing.lower_valve.to_json();
  }
  nlohmann::json fixed = nlohmann::json::object();
  for (const auto& e : params.table())
    fixed[e.name] = {{"value", e.value}, {"unit", e.unit}, {"description", e.description}};
  fixed["valve_model"] = to_string(params.valve_model);
  j["fixed_parameters"] = fixed;
  nlohmann::json assess = nlohmann::json::array();
  for (const auto& a : assessment) {
    nlohmann::json r = {{"design", a.design}, {"excitation", a.excitation}, {"flags", a.flags}};
    for (int i = 0; i < kNumOutputs; ++i)
      r["peak_abs"][kPhysicalOutputNames[static_cast<std::size_t>(i)]] =
          a.run.peak_abs[static_cast<std::size_t>(i)];
    for (int i : {kOutZddS, kOutFtR, kOutFtL, kOutDeltaR})
      r["rms"][kPhysicalOutputNames[static_cast<std::size_t>(i)]] =
          a.run.rms[static_cast<std::size_t>(i)];
    r["solver"] = {{"steps", a.run.stats.steps},
                   {"rhs_evaluations", a.run.stats.rhs_evaluations},
                   {"seconds", a.run.seconds}};
    assess.push_back(r);
  }
  j["assessment"] = assess;
  j["timing"] = {{"total_s", seconds},
                 {"sizing_s", seconds_sizing},
                 {"optimisation_s", seconds_optimisation},
                 {"assessment_s", seconds_assessment},
                 {"benchmark_cost_evaluation_s", benchmark.cost.seconds}};
  return j;
}

std::string PhysicalStageReport::table() const {
  std::ostringstream os;
  const double J_ob = optimised_benchmark.cost.J;
  auto row = [&](const StageDesign& d) {
    char buf[256];
    const double pct = 100.0 * (J_ob - d.cost.J) / J_ob;
    std::snprintf(buf, sizeof buf, "%-30s %-14s %10.1f %9.2f %9.3f  %s\n", d.label.c_str(),
                  d.network.c_str(), d.cost.J, pct, d.cost.peak_roll * kRadToDeg,
                  d.feasible ? "yes" : "NO");
    os << buf << "    " << parameter_text(d.design) << "\n";
    for (const auto& f : d.cost.flags) os << "    flag: " << f << "\n";
  };
  char head[256];
  std::snprintf(head, sizeof head, "%-30s %-14s %10s %9s %9s  %s\n", "design", "network", "J (N)",
                "dJ (%)", "roll (deg)", "feasible");
  os << head;
  row(benchmark);
  row(optimised_benchmark);
  row(realised);
  os << "dJ: improvement over the optimised physical benchmark; roll limit = physical benchmark's "
     << format_number(benchmark.cost.peak_roll * kRadToDeg) << " deg\n";
  return os.str();
}

std::vector<PlotFiles> write_stage_plots(const PhysicalStageReport& rep,
                                         const std::filesystem::path& dir) {
  std::vector<PlotFiles> out;
  out.push_back(write_fit_plot(rep.sizing.accumulator_inlet, rep.params, dir));
  if (rep.params.valve_model == ValveModel::kOrifice) {
    out.push_back(write_fit_plot(rep.sizing.upper_valve, rep.params, dir));
    out.push_back(write_fit_plot(rep.sizing.lower_valve, rep.params, dir));
  }
  if (rep.assessment.empty()) return out;
  auto series = [&](const std::string& excitation, int output, double scale) {
    std::vector<PlotSeries> s;
    for (const auto& a : rep.assessment) {
      if (a.excitation != excitation) continue;
      PlotSeries p{a.design, a.run.time, {}, "lines"};
      p.y.reserve(a.run.time.size());
      for (Eigen::Index k = 0; k < a.run.outputs.rows(); ++k)
        p.y.push_back(scale * a.run.outputs(k, output));
      s.push_back(std::move(p));
    }
    return s;
  };
  out.push_back(write_plot(dir, "physical_cost", "Cost and constraint responses (physical model)",
                           {{"(a) total right suspension force F_R, single-wheel bump", "time (s)",
                             "F_R (N)", series("bump", kOutFR, 1.0)},
                            {"(b) sprung-mass roll angle, fishhook", "time (s)", "theta (deg)",
                             series("fishhook", kOutTheta, kRadToDeg)}}));
  out.push_back(write_plot(dir, "physical_bump", "Single-wheel bump (physical model)",
                           {{"(a) right suspension travel (compression +)", "time (s)",
                             "Delta_R (mm)", series("bump", kOutDeltaR, 1e3)},
                            {"(b) right tyre-contact force (dynamic)", "time (s)", "F_tR (N)",
                             series("bump", kOutFtR, 1.0)}}));
  out.push_back(write_plot(dir, "physical_fishhook", "Fishhook (physical model)",
                           {{"(c) right suspension travel (compression +)", "time (s)",
                             "Delta_R (mm)", series("fishhook", kOutDeltaR, 1e3)},
                            {"(d) right tyre-contact force (dynamic)", "time (s)", "F_tR (N)",
                             series("fishhook", kOutFtR, 1.0)}}));
  out.push_back(write_plot(dir, "physical_rough_road", "ISO 8608 rough road (physical model)",
                           {{"(e) central body vertical acceleration", "time (s)", "zdd_s (m/s^2)",
                             series("rough_road", kOutZddS, 1.0)},
                            {"(f) right tyre-contact force (dynamic)", "time (s)", "F_tR (N)",
                             series("rough_road", kOutFtR, 1.0)}}));
  return out;
}

}  // namespace hisnet::study
