// The written forms of the physical study (physical_study.h): report JSON, the results table and
// the figures.
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

#include "runtime/numerics/number_format.h"
#include "study/candidate_result.h"
#include "study/design_record.h"
#include "study/physical_study.h"

namespace hisnet::study {

using namespace physical;  // the physical evaluator's results this report shows

namespace {

using runtime::format_number;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The design record's core of one of the three designs (design_record.h): its part values with
// their units, and how the optimisation (if any) found them.
DesignRecord stage_record(const StageDesign& d, double J_benchmark, double J_optimised) {
  DesignRecord r;
  r.id = d.id;
  r.role = d.role;
  r.network = d.network;
  r.J = d.cost.ok ? d.cost.J : std::numeric_limits<double>::infinity();
  r.peak_roll_deg =
      d.cost.ok ? d.cost.peak_roll * kRadToDeg : std::numeric_limits<double>::infinity();
  r.feasible = d.feasible;
  r.improvement_vs_benchmark_pct = improvement_pct(J_benchmark, r.J);
  r.improvement_vs_optimised_benchmark_pct = improvement_pct(J_optimised, r.J);
  const nlohmann::json parts = d.design.parameters_json();
  for (const auto& [name, v] : parts.items()) {
    r.parameters.push_back(name);
    r.values[name] = v.at("value").get<double>();
    r.units[name] = v.at("unit").get<std::string>();
  }
  const nlohmann::json& o = d.optimisation;
  r.config_hash = d.config_hash;
  if (o.is_null()) {
    r.status = d.cost.ok ? "evaluated" : "failed";
    r.message = d.cost.ok ? "" : d.cost.message;
    r.evaluations = 1;
    r.seconds = d.cost.seconds;
    return r;
  }
  for (const auto& [name, hit] : o.at("on_bound").items())
    r.on_bound[name] = hit.get<std::string>();
  r.status = o.at("status").get<std::string>();
  r.message = d.cost.ok ? o.at("message").get<std::string>() : d.cost.message;
  r.evaluations = o.at("evaluations").get<int>();
  r.seconds = o.at("seconds").get<double>();
  r.seed = o.at("seed").get<std::uint64_t>();
  return r;
}

nlohmann::json design_json(const StageDesign& d, double J_benchmark, double J_optimised) {
  nlohmann::json j = stage_record(d, J_benchmark, J_optimised).to_json();
  j["label"] = d.label;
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
  const double J_b = benchmark.cost.J, J_ob = optimised_benchmark.cost.J;
  j["record_format"] = kDesignRecordFormat;
  j["benchmark"] = design_json(benchmark, J_b, J_ob);
  j["optimised_benchmark"] = design_json(optimised_benchmark, J_b, J_ob);
  j["realised"] = design_json(realised, J_b, J_ob);
  j["realised"]["start"] = design_json(realised_start, J_b, J_ob);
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
  const auto finite_or_null = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
  };
  j["improvement"] = {{"pct", improvement_pct},
                      {"uncertainty_pct", finite_or_null(improvement_uncertainty_pct)},
                      {"established", improvement_established},
                      {"tight_rtol", tight_rtol},
                      {"J_tight",
                       {{"optimised_benchmark", finite_or_null(J_tight_optimised_benchmark)},
                        {"realised", finite_or_null(J_tight_realised)}}}};
  j["threads"] = threads;
  j["limit_policy"] = {{"allow_cavitation", policy.allow_cavitation},
                       {"allow_lift_off", policy.allow_lift_off}};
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
  os << improvement_sentence() << "\n";
  return os.str();
}

std::string PhysicalStageReport::improvement_sentence() const {
  char buf[320];
  if (!std::isfinite(improvement_uncertainty_pct)) {
    std::snprintf(buf, sizeof buf,
                  "realised vs optimised physical benchmark: %+.3f %% in J; its solver uncertainty "
                  "is unknown (a design could not be evaluated at rtol %g): not called an "
                  "improvement",
                  improvement_pct, tight_rtol);
  } else if (!realised.feasible || !optimised_benchmark.feasible) {
    std::snprintf(buf, sizeof buf,
                  "realised vs optimised physical benchmark: %+.3f %% in J, solver uncertainty "
                  "%.3f %%: not called an improvement, %s infeasible (the flags say why)",
                  improvement_pct, improvement_uncertainty_pct,
                  !realised.feasible && !optimised_benchmark.feasible
                      ? "both designs are"
                      : (!realised.feasible ? "the realised design is"
                                            : "the optimised physical benchmark is"));
  } else {
    std::snprintf(buf, sizeof buf,
                  "realised vs optimised physical benchmark: %+.3f %% in J, solver uncertainty "
                  "%.3f %% (the same designs at rtol %g): %s",
                  improvement_pct, improvement_uncertainty_pct, tight_rtol,
                  improvement_established ? "an improvement"
                                          : "not an improvement beyond the solver's uncertainty");
  }
  return buf;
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
