#include "cli/report/design_report.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cli/ride_objective.h"

#include "network/element.h"
#include "runtime/vehicle/full_car_parameters.h"

namespace hisnet::cli::report {

using study::CandidateResult;
using study::DesignReport;

// J's unit: its objective output's (cli/ride_objective.h).
std::string objective_unit(const study::DesignReport& r) {
  switch (r.options.cost.output) {
    case runtime::half_car::kZs:
    case runtime::half_car::kDeltaL:
    case runtime::half_car::kDeltaR:
      return "m";
    case runtime::half_car::kZddS:
      return "m/s^2";
    default:
      return "N";
  }
}

namespace {

// The mechanical element of the roll mode a parameter is (docs/MODEL.md §3.6).
std::string mechanical_text(const std::string& name, double v) {
  if (!study::is_parameter_name(name)) return "";
  switch (study::parameter_kind(name)) {
    case study::ParameterKind::kResistance:
      return fmt::format("c = {:.3g} N s/m", v);
    case study::ParameterKind::kInertance:
      return fmt::format("b = {:.3g} kg", v);
    case study::ParameterKind::kCompliance:
    case study::ParameterKind::kAccumulator:
      return fmt::format("k = {:.3g} N/m", v);
  }
  return "";
}

std::string num(double v, const char* format = "{:.2f}") {
  if (!std::isfinite(v)) return "n/a";
  std::string s = fmt::format(fmt::runtime(format), v);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

std::string j_unit(const DesignReport& r) { return objective_unit(r); }
// J's number: two decimals for a force in N, five significant digits otherwise.
std::string j_num(const DesignReport& r, double J) {
  return j_unit(r) == "N" ? num(J) : num(J, "{:.5g}");
}
std::string j_text(const DesignReport& r, double J) { return j_num(r, J) + " " + j_unit(r); }

std::string short_status(const std::string& s) {
  if (s == "budget_exhausted") return "budget";
  return s;
}

nlohmann::ordered_json bounds_json(const study::DesignBounds& b) {
  nlohmann::ordered_json j{{"R", {b.R.lower, b.R.upper}},
                           {"I", {b.I.lower, b.I.upper}},
                           {"C", {b.C.lower, b.C.upper}},
                           {"C_A", {b.C_A.lower, b.C_A.upper}}};
  for (const auto& [name, v] : b.overrides) j[name] = {v.lower, v.upper};
  return j;
}

nlohmann::ordered_json cost_settings(const runtime::CostOptions& c) {
  const auto& f = c.fishhook;
  const bool paper = c.output == runtime::half_car::kFR && c.ride == runtime::RideCase::kBump;
  return {{"cost", paper ? (c.norm == runtime::CostNorm::kPeak ? "peak |F_R|" : "RMS F_R")
                         : cli::ride_objective_text(c)},
          {"bump",
           {{"height_m", c.bump.height},
            {"length_m", c.bump.length},
            {"speed_m_s", c.bump.speed},
            {"wheel", c.bump.wheel == runtime::Wheel::kRight ? "right" : "left"},
            {"start_s", c.bump.start_time},
            {"duration_s", c.bump.duration}}},
          {"fishhook",
           {{"steering_scalar", f.steering_scalar},
            {"dwell_s", f.dwell},
            {"hold_s", f.hold},
            {"steering_rate_deg_s", f.steering_rate},
            {"speed_m_s", f.vehicle.speed},
            {"acceleration_limit_g", f.acceleration_limit_g},
            {"start_s", f.start_time},
            {"duration_s", f.duration}}},
          {"step_s", c.step}};
}

}  // namespace

namespace {

// The improvement over the optimised benchmark, only when that reference was actually
// optimised (feasible); "n/a" otherwise.
std::string vs_optimised(const DesignReport& r, const CandidateResult& c, const char* unit = "%") {
  return r.optimised_benchmark.feasible ? num(c.improvement_vs_optimised_benchmark_pct) + unit
                                        : "n/a";
}

bool is_tied(const DesignReport& r, std::size_t i) {
  return std::find(r.tied_with_best.begin(), r.tied_with_best.end(), i) != r.tied_with_best.end();
}

std::string certificate_text(const CandidateResult& c) {
  if (c.status == "failed") return "FAILED (message below)";
  if (c.family_optimum) {
    return fmt::format("{} (family {}'s optimum)", c.certified ? "yes" : "NO", c.family);
  }
  const std::string spread =
      std::isfinite(c.spread_pct) ? fmt::format("{:.3f} %", c.spread_pct) : std::string("-");
  return fmt::format("{} ({}, {} sets)", c.certified ? "yes" : "NO", spread, c.starts);
}

std::string best_sentence(const DesignReport& r) {
  const CandidateResult& c = r.candidates[*r.best];
  std::string s = fmt::format("best: {} ({}), J = {}: {} % better than the benchmark", c.id,
                              c.network, j_text(r, c.J), num(c.improvement_vs_benchmark_pct));
  s += r.optimised_benchmark.feasible
           ? fmt::format(", {} % better than the optimised benchmark",
                         num(c.improvement_vs_optimised_benchmark_pct))
           : std::string(
                 " (no improvement over the optimised benchmark is stated: its "
                 "optimisation found no feasible point)");
  if (!c.certified) {
    s += std::isfinite(c.spread_pct)
             ? "; not certified: its start sets disagree by " + num(c.spread_pct, "{:.3f}") + " %"
             : std::string(
                   "; not certified: too few start sets ran or found a feasible point "
                   "(raise --budget)");
  }
  if (!r.tied_with_best.empty()) {
    std::string ids;
    for (std::size_t i : r.tied_with_best) ids += (ids.empty() ? "" : ", ") + r.candidates[i].id;
    s += "; not separated from " + ids + " (within the search's uncertainty)";
  }
  return s;
}

// "failed: 2 candidates (N3, N7) ..." (empty when none failed).
std::string failures_sentence(const DesignReport& r) {
  std::string ids;
  std::size_t n = 0;
  for (const CandidateResult& c : r.candidates) {
    if (c.status != "failed") continue;
    ids += (n++ == 0 ? "" : ", ") + c.id;
  }
  if (n == 0) return "";
  return fmt::format(
      "failed: {} candidate{} ({}) could not be computed (the message is with its values); the "
      "others are complete, and a rerun with the same --out retries only the failed ones",
      n, n == 1 ? "" : "s", ids);
}

// "families: 12 among 17 candidates; of their 66 pairs ..." (empty without family marks).
std::string families_sentence(const DesignReport& r) {
  const study::FamilySeparation& f = r.family_separation;
  if (f.families.empty() && f.without_model.empty()) return "";
  std::string s = fmt::format(
      "families: {} among {} candidates (members realise the same G(s); a member's row "
      "shows its own values at its family's optimum)",
      f.families.size() + f.without_model.size(), r.candidates.size());
  if (!f.without_model.empty()) {
    std::string ids;
    for (const auto& id : f.without_model) ids += (ids.empty() ? "" : ", ") + id;
    s += fmt::format("; {} not compared (no member's model could be built: {})",
                     f.without_model.size(), ids);
  }
  if (f.pairs() == 0) return s;
  s += fmt::format(
      "; of the {} pairs of families, {} are proven to realise different sets of G(s) ({} by "
      "the support of P and Q, {} by the dimension)",
      f.pairs(), f.different_support + f.different_dimension, f.different_support,
      f.different_dimension);
  if (f.undecided.empty()) return s + ", none undecided";
  std::string pairs;
  for (const auto& [a, b] : f.undecided) pairs += (pairs.empty() ? "" : ", ") + a + "~" + b;
  return s + fmt::format("; {} undecided: {}", f.undecided.size(), pairs);
}

// The full car's columns of a design ("-" for the half car's study).
std::string pitch_text(const CandidateResult& c) {
  return c.full_car ? num(c.full_car->peak_pitch_deg, "{:.4f}") : "-";
}
std::string warp_text(const CandidateResult& c) {
  return c.full_car ? num(c.full_car->warp / 1e3, "{:.4f}") : "-";
}

// The full car's load cases and constraints in one sentence (docs/MODEL.md §5.8).
std::string full_car_sentence(const DesignReport& r) {
  const auto& o = *r.options.full_car;
  const auto& cost = r.options.cost;
  const std::string corner(
      runtime::full_car::kCornerNames[static_cast<std::size_t>(o.bump_corner)]);
  return fmt::format(
      "Full car (7-DOF, docs/MODEL.md §5.8), {}. Cost J = {}{}; constraints, each no worse "
      "than the benchmark's: peak roll over the "
      "fishhook <= {:.4f} deg, peak pitch over {} g braking <= {} deg, static warp stiffness "
      "<= {} kN/m{}. Derivative-free (no exact full-car gradients yet). Improvement = 100 (J_ref - "
      "J)/J_ref.",
      r.options.host_netlist.empty()
          ? std::string(optimization::to_string(o.layout)) +
                " layout, the candidates at every accumulator branch"
          : std::string("the pipelines of a full-car host (docs/MODEL.md §3.9), the candidates "
                        "at its --replace sites"),
      cli::ride_objective_text(cost, corner),
      cost.ride == runtime::RideCase::kBump
          ? fmt::format(" (a {} m x {} m half-sine under the {} wheel at {} m/s)", cost.bump.height,
                        cost.bump.length, corner, cost.bump.speed)
          : std::string(" (two tracks, the rear wheels a wheelbase behind, docs/MODEL.md §5.7)"),
      r.theta_ref_deg, o.braking.deceleration_g, pitch_text(r.benchmark),
      r.benchmark.full_car ? num(r.benchmark.full_car->warp * o.warp_limit / 1e3, "{:.4f}") : "-",
      o.warp_limit == 1.0 ? "" : fmt::format(" ({} x the benchmark's)", o.warp_limit));
}

}  // namespace

std::string values_text(const CandidateResult& c) {
  std::string out;
  for (const auto& p : c.parameters) {
    auto it = c.values.find(p);
    if (it == c.values.end()) continue;
    if (!out.empty()) out += ", ";
    out += fmt::format("{} = {:.3g} {}", p, it->second, study::parameter_unit(p));
    if (auto m = c.mechanical.find(p); m != c.mechanical.end()) {
      out += " (" + mechanical_text(p, m->second) + ")";
    }
    if (auto b = c.on_bound.find(p); b != c.on_bound.end()) {
      const bool limit = b->second == "zero" || b->second == "infinity";
      out += limit ? " [at the limit " + b->second +
                         (c.reduces_to.empty() ? "" : ": " + c.reduces_to) + "]"
                   : " [" + b->second + " bound]";
    }
  }
  return out;
}

nlohmann::ordered_json report_json(const DesignReport& r, const StudyContext& c) {
  nlohmann::ordered_json j;
  // Every design below (benchmark, optimised_benchmark, candidates, physical) starts with the
  // design record's core (study/design_record.h).
  j["record_format"] = study::kDesignRecordFormat;
  j["settings"] = {
      {"elements", c.elements},
      {"host", c.host.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(c.host)},
      {"replace", c.sites},
      {"budget", r.options.budget},
      {"seed", r.options.seed},
      {"threads", r.threads},
      {"theta_ref_deg", r.theta_ref_deg},
      {"roll_mode_area_m2", study::roll_mode_area(r.vehicle)},
      {"max_pole_magnitude_rad_s", r.options.max_pole_magnitude},
      {"bounds", bounds_json(r.options.bounds)},
      {"load_cases", cost_settings(r.options.cost)},
      {"vehicle", r.vehicle.to_json()}};
  j["settings"]["vehicle_model"] = r.options.full_car ? "full-car" : "half-car";
  if (r.options.full_car) {
    // The half car's bump wheel plays no part: the full car's corner is full_car.bump_corner.
    j["settings"]["load_cases"]["bump"].erase("wheel");
    const std::string corner(
        runtime::full_car::kCornerNames[static_cast<std::size_t>(r.options.full_car->bump_corner)]);
    j["settings"]["load_cases"]["cost"] = cli::ride_objective_text(r.options.cost, corner);
    j["settings"]["full_car"] = r.options.full_car->to_json();
    // A full-car host's pipelines are its own layout (docs/MODEL.md §3.9).
    if (!r.options.host_netlist.empty()) j["settings"]["full_car"]["layout"] = "host";
    // The full car's own numbers (settings.vehicle is its front axle, the half car).
    j["settings"]["full_car"]["car"] =
        runtime::FullCarParameters::with_front_axle(r.vehicle).to_json();
    if (r.benchmark.full_car) {
      j["settings"]["pitch_ref_deg"] = study::finite_or_null(r.benchmark.full_car->peak_pitch_deg);
      j["settings"]["warp_ref_N_per_m"] = study::finite_or_null(r.benchmark.full_car->warp);
      j["settings"]["warp_limit_N_per_m"] =
          study::finite_or_null(r.benchmark.full_car->warp * r.options.full_car->warp_limit);
    }
  }
  j["benchmark"] = r.benchmark.to_json();
  j["optimised_benchmark"] = r.optimised_benchmark.to_json();
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.ranking.size(); ++k) {
    const CandidateResult& cand = r.candidates[r.ranking[k]];
    nlohmann::ordered_json e = cand.to_json();
    e["rank"] = k + 1;
    e["reused"] = cand.reused;
    list.push_back(std::move(e));
  }
  j["candidates"] = std::move(list);
  {
    const study::FamilySeparation& f = r.family_separation;
    nlohmann::ordered_json undecided = nlohmann::ordered_json::array();
    for (const auto& [a, b] : f.undecided) undecided.push_back({a, b});
    j["families"] = {{"count", f.families.size() + f.without_model.size()},
                     {"ids", f.families},
                     {"pairs", f.pairs()},
                     {"different_support", f.different_support},
                     {"different_dimension", f.different_dimension},
                     {"undecided", undecided},
                     {"without_model", f.without_model}};
  }
  j["best"] =
      r.best ? nlohmann::ordered_json(r.candidates[*r.best].id) : nlohmann::ordered_json(nullptr);
  j["reused"] = r.reused;
  j["seconds"] = r.seconds;
  j["files"] = c.files;
  if (!c.plot_note.empty()) j["plot_note"] = c.plot_note;
  return j;
}

std::string ranked_table(const DesignReport& r) {
  std::string out;
  const CandidateResult& b = r.benchmark;
  const CandidateResult& ob = r.optimised_benchmark;
  const bool full_car = r.options.full_car.has_value();
  if (full_car) out += full_car_sentence(r) + "\n\n";
  out += fmt::format("benchmark            J = {}, peak roll {} deg (the roll constraint); {}\n",
                     j_text(r, b.J), num(b.peak_roll_deg, "{:.4f}"), values_text(b));
  out += fmt::format(
      "optimised benchmark  J = {} ({} % vs benchmark), peak roll {} deg, margin {} deg, {}; "
      "{}\n\n",
      j_text(r, ob.J), num(ob.improvement_vs_benchmark_pct), num(ob.peak_roll_deg, "{:.4f}"),
      num(ob.constraint_margin_deg, "{:.4f}"), short_status(ob.status), values_text(ob));
  out += fmt::format("{:>4}  {:<5} {:<16} {:>10} {:>9} {:>9} {:>10} {:>10}  {}{:<7} {:<8} {}\n",
                     "rank", "id", "network", "J (" + j_unit(r) + ")", "vs bench", "vs opt.b",
                     "roll (deg)", "margin",
                     full_car ? fmt::format("{:>11} {:>12}  ", "pitch (deg)", "warp (kN/m)") : "",
                     "family", "feasible", "certified (spread)");
  for (std::size_t k = 0; k < r.ranking.size(); ++k) {
    const std::size_t i = r.ranking[k];
    const CandidateResult& c = r.candidates[i];
    out += fmt::format(
        "{:>4}{} {:<5} {:<16} {:>10} {:>8}% {:>9} {:>10} {:>10}  {}{:<7} {:<8} {}{}{}\n", k + 1,
        is_tied(r, i) ? "=" : " ", c.id, c.network, j_num(r, c.J),
        num(c.improvement_vs_benchmark_pct), vs_optimised(r, c), num(c.peak_roll_deg, "{:.4f}"),
        num(c.constraint_margin_deg, "{:.4f}"),
        full_car ? fmt::format("{:>11} {:>12}  ", pitch_text(c), warp_text(c)) : "",
        c.family.empty() ? "-" : c.family, c.feasible ? "yes" : "NO", certificate_text(c),
        c.at_limit ? " = " + c.reduces_to : std::string(), c.reused ? " (reused)" : "");
  }
  if (!r.tied_with_best.empty()) {
    out += "(= : within the search's uncertainty of the best, which is not separated from them)\n";
  }
  out += "\nelement values (SI; mechanical equivalents with the roll-mode area A = A_u + A_l = " +
         fmt::format("{:.4g} m^2", study::roll_mode_area(r.vehicle)) +
         ", none for elements placed in a pipeline with --host, where no one area applies):\n";
  for (std::size_t k = 0; k < r.ranking.size(); ++k) {
    const CandidateResult& c = r.candidates[r.ranking[k]];
    out += fmt::format("  {:<5} {}\n", c.id, values_text(c));
    if (!c.feasible || !c.message.empty()) {
      if (!c.feasible) out += fmt::format("        {}\n", c.message);
    }
  }
  if (const std::string f = families_sentence(r); !f.empty()) out += "\n" + f + "\n";
  if (const std::string f = failures_sentence(r); !f.empty()) out += "\n" + f + "\n";
  if (r.best) {
    out += "\n" + best_sentence(r) + "\n";
  } else {
    out += "\nbest: none (no candidate is feasible)\n";
  }
  return out;
}

std::string report_markdown(const DesignReport& r, const StudyContext& c) {
  std::string md = "# hisnet design report\n\n";
  md += fmt::format(
      "Candidates: {} ({} networks){}. Budget {} evaluations per optimisation, seed {}, {} "
      "threads, {:.1f} s ({} results reused from runs.jsonl).\n\n",
      c.elements, r.candidates.size(),
      c.host.empty()
          ? ""
          : ", placed in " + c.host + " at " + fmt::format("{}", fmt::join(c.sites, ",")),
      r.options.budget, r.options.seed, r.threads, r.seconds, r.reused);
  const auto& cost = r.options.cost;
  if (r.options.full_car) {
    md += full_car_sentence(r) + "\n\n";
  } else {
    const bool paper =
        cost.output == runtime::half_car::kFR && cost.ride == runtime::RideCase::kBump;
    md += fmt::format(
        "Cost J = {}{}; constraint: peak roll over the fishhook (steering scalar {}, dwell {} s, "
        "{} m/s) <= {:.4f} deg, the benchmark's. Improvement = 100 (J_ref - J)/J_ref.\n\n",
        paper ? std::string(cost.norm == runtime::CostNorm::kPeak ? "peak |F_R|" : "RMS F_R") +
                    " of the total right strut force over"
              : cli::ride_objective_text(cost),
        cost.ride == runtime::RideCase::kBump
            ? fmt::format("{} a {} m x {} m half-sine bump under the {} wheel at {} m/s",
                          paper ? "" : ",", cost.bump.height, cost.bump.length,
                          cost.bump.wheel == runtime::Wheel::kRight ? "right" : "left",
                          cost.bump.speed)
            : std::string(),
        cost.fishhook.steering_scalar, cost.fishhook.dwell, cost.fishhook.vehicle.speed,
        r.theta_ref_deg);
  }
  md += "| | J (" + j_unit(r) +
        ") | vs benchmark | peak roll (deg) | values |\n|---|---|---|---|---|\n";
  for (const CandidateResult* b : {&r.benchmark, &r.optimised_benchmark}) {
    md += fmt::format("| {} | {} | {} % | {} | {} |\n", b->id, j_num(r, b->J),
                      num(b->improvement_vs_benchmark_pct), num(b->peak_roll_deg, "{:.4f}"),
                      values_text(*b));
  }
  md += "\n## Ranked candidates\n\n";
  md += "| rank | id | network | J (" + j_unit(r) +
        ") | vs benchmark | vs optimised benchmark | peak roll (deg) "
        "| margin (deg) | family | feasible | certified (spread) |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < r.ranking.size(); ++k) {
    const CandidateResult& x = r.candidates[r.ranking[k]];
    std::string expr = x.network;
    for (std::size_t p = expr.find('|'); p != std::string::npos; p = expr.find('|', p + 2)) {
      expr.replace(p, 1, "\\|");
    }
    md += fmt::format("| {} | {} | `{}` | {} | {} % | {} | {} | {} | {} | {} | {} |\n", k + 1, x.id,
                      expr, j_num(r, x.J), num(x.improvement_vs_benchmark_pct),
                      vs_optimised(r, x, " %"), num(x.peak_roll_deg, "{:.4f}"),
                      num(x.constraint_margin_deg, "{:.4f}"), x.family.empty() ? "-" : x.family,
                      x.feasible ? "yes" : "no", certificate_text(x));
  }
  if (r.options.full_car) {
    md +=
        "\n## Full-car constraints\n\nPeak pitch over braking (<= the benchmark's for a "
        "feasible design) and static warp stiffness (<= --warp-limit x the benchmark's).\n\n| id | "
        "peak pitch (deg) | warp (kN/m) "
        "|\n|---|---|---|\n";
    for (const CandidateResult* b : {&r.benchmark, &r.optimised_benchmark}) {
      md += fmt::format("| {} | {} | {} |\n", b->id, pitch_text(*b), warp_text(*b));
    }
    for (std::size_t k = 0; k < r.ranking.size(); ++k) {
      const CandidateResult& x = r.candidates[r.ranking[k]];
      md += fmt::format("| {} | {} | {} |\n", x.id, pitch_text(x), warp_text(x));
    }
  }
  md += fmt::format(
      "\n## Element values\n\nSI units; mechanical equivalents c = A^2 R, b = A^2 I, k = A^2/C "
      "with the roll-mode area A = A_u + A_l = {:.4g} m^2 (none for elements placed in a "
      "pipeline with --host, where no one area applies). A value on a bound means a "
      "degenerate (simpler) layout.\n\n",
      study::roll_mode_area(r.vehicle));
  for (std::size_t k = 0; k < r.ranking.size(); ++k) {
    const CandidateResult& x = r.candidates[r.ranking[k]];
    md += fmt::format("- **{}** `{}`: {}\n", x.id, x.network,
                      x.status == "failed" ? "FAILED: " + x.message : values_text(x));
  }
  if (const std::string f = families_sentence(r); !f.empty()) md += "\n" + f + ".\n";
  if (const std::string f = failures_sentence(r); !f.empty()) md += "\n" + f + ".\n";
  if (r.best) {
    md += "\n**" + best_sentence(r) + "**\n";
  } else {
    md += "\n**No feasible candidate.**\n";
  }
  md += "\n## Figures\n\n";
  std::vector<std::string> figures = {"bump_F_R", "fishhook_theta", "bump_Delta_R", "bump_F_tR"};
  std::string data = "bump.csv, fishhook.csv";
  if (r.options.full_car) {  // the bump's corner, and pitch over braking (report/plots.h)
    const std::string corner(
        runtime::full_car::kCornerNames[static_cast<std::size_t>(r.options.full_car->bump_corner)]);
    figures = {"bump_F_" + corner, "fishhook_theta", "braking_phi", "bump_Delta_" + corner,
               "bump_F_t" + corner};
    data += ", braking.csv";
  }
  for (const std::string& f : figures) md += fmt::format("![{0}]({0}.png)\n", f);
  if (!c.plot_note.empty()) md += "\nNote: " + c.plot_note + "\n";
  md += "\nTime histories: " + data + " (SI units; columns <output>_<design>).\n";
  return md;
}

}  // namespace hisnet::cli::report
