#include "cli/pareto_command.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "cli/design_flags.h"
#include "cli/design_run.h"
#include "cli/option_names.h"
#include "cli/report/pareto_report.h"
#include "cli/ride_objective.h"
#include "cli/strict_numbers.h"
#include "network/errors.h"
#include "runtime/errors.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "study/pareto_study.h"

namespace hisnet::cli {

namespace fs = std::filesystem;

namespace {

struct ParetoCommand {
  DesignCommand design;
  study::ParetoOptions pareto;
  std::string roll_range;
  std::string objectives = "J,peak_roll";
  std::string road_class = "C";
  int top = 0;
  const CLI::Option* cost_flag = nullptr;  ///< design's --cost, to refuse "peak" on the road
  const CLI::Option* road_class_flag = nullptr;
  const CLI::Option* road_speed_flag = nullptr;
};

// "J,peak_roll", "OUTPUT,peak_roll" (the bump output J measures; J = F_R, the paper's) or
// "road:OUTPUT,peak_roll" (the output's stationary RMS on the ISO 8608 road, docs/MODEL.md §5.6).
void apply_objectives(const std::string& text, const std::string& road_class,
                      runtime::CostOptions& cost) {
  const auto comma = text.find(',');
  std::string first = text.substr(0, comma);
  const std::string second = comma == std::string::npos ? "" : text.substr(comma + 1);
  std::string outputs;
  for (const auto o : runtime::cost_outputs()) {
    outputs += ", " + std::string(runtime::half_car::kOutputNames[o]);
  }
  const std::string expected = "; expected FIRST,peak_roll with FIRST one of J" + outputs +
                               " (over the bump) or road:OUTPUT (its RMS on the ISO road)";
  if (second != "peak_roll") {
    throw ValueError("--objectives " + text +
                     ": the second objective must be peak_roll (the fishhook's peak roll, the "
                     "epsilon constraint)" +
                     expected);
  }
  apply_ride_objective(first, road_class, cost, "--objectives");
}

// "0.8:1.2" -> roll_low, roll_high.
void apply_roll_range(const std::string& text, study::ParetoOptions& o) {
  if (text.empty()) return;
  const auto bad = [&](const std::string& why) {
    return ValueError("--roll-range " + text + ": " + why +
                      "; expected LO:HI, multiples of the benchmark's peak roll, e.g. 0.8:1.2");
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw bad("malformed");
  const auto lo = parse_decimal(text.substr(0, colon));
  const auto hi = parse_decimal(text.substr(colon + 1));
  if (!lo || !hi) throw bad("LO and HI must be finite decimal numbers");
  o.roll_low = *lo;
  o.roll_high = *hi;
}

// The ranked candidates to sweep: every usable one, or the best `top`.
std::vector<std::size_t> chosen_candidates(const study::DesignReport& r, int top) {
  std::vector<std::size_t> out;
  for (const std::size_t i : r.ranking) {
    if (r.candidates[i].status == "failed") continue;
    if (top > 0 && static_cast<int>(out.size()) >= top) break;
    out.push_back(i);
  }
  return out;
}

void run(const ParetoCommand& c) {
  DesignRequest q = request_from_flags(c.design);
  if (c.objectives.starts_with("road:") && c.design.flags.load.norm == "peak" &&
      c.cost_flag != nullptr && c.cost_flag->count() > 0) {
    throw ValueError("--cost peak with --objectives " + c.objectives +
                     ": a random road has no peak; its J is the RMS (drop --cost)");
  }
  if (!c.objectives.starts_with("road:")) {
    for (const CLI::Option* flag : {c.road_class_flag, c.road_speed_flag}) {
      if (flag != nullptr && flag->count() > 0) {
        throw ValueError(flag->get_name() +
                         " applies only to a road objective (--objectives "
                         "road:OUTPUT,peak_roll); --objectives " +
                         c.objectives + " measures J over the bump");
      }
    }
  }
  apply_objectives(c.objectives, c.road_class, q.options.cost);
  q.names.add("cost.output", "--objectives");
  q.validate();
  study::ParetoOptions po = c.pareto;
  apply_roll_range(c.roll_range, po);
  OptionNames names;
  names.add("points", "--points");
  names.add("roll_low", "--roll-range");
  names.add("roll_high", "--roll-range");
  names.add("point_evaluations", "--point-evaluations");
  names.check([&] { po.validate(); });
  if (c.top < 0) throw ValueError("--top: " + std::to_string(c.top) + " must be >= 0 (0 = all)");

  const std::optional<FolderStudy> stage = run_study_in_folder(q);
  if (!stage) return;  // an MPI worker rank: its share of the study is done
  const std::vector<study::DesignCandidate>& cands = stage->candidates;
  const runtime::NetworkModel& bench = stage->benchmark;
  const study::DesignReport& design = stage->report;

  const fs::path store_path = q.out / "fronts.jsonl";
  if (q.fresh) fs::remove(store_path);
  study::ResultStore store(store_path.string(), study::kParetoFrontFormat);
  if (store.skipped_lines() > 0 && !q.json) std::cerr << "note: " << store.rejected_note() << "\n";
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const study::ParetoReport report = study::run_pareto(
      design, bench, cands, chosen_candidates(design, c.top), po, &store,
      [&](int done, int total, const study::ParetoFront& f) {
        if (q.json) return;
        std::cerr << fmt::format("{}front {}/{}: {}{}{}", terminal ? "\r" : "", done, total, f.id,
                                 f.reused ? " (reused)" : fmt::format(" ({:.1f} s)", f.seconds),
                                 terminal && done < total ? "        " : "\n");
      });
  const report::ParetoFiles files = report::write_pareto_outputs(q.out, report, q.plots);
  if (q.json) {
    std::cout << report.to_json().dump(2) << "\n";
    return;
  }
  std::cout << report::pareto_markdown(report) << "\nwritten to " << q.out.string() << ":";
  for (const auto& p : files.written) std::cout << " " << p.filename().string();
  for (const auto& p : files.plots.images) std::cout << " " << p.filename().string();
  std::cout << "\n";
  if (!files.plots.note.empty()) std::cout << "note: " << files.plots.note << "\n";
}

}  // namespace

void add_pareto_command(CLI::App& app) {
  auto c = std::make_shared<ParetoCommand>();
  c->design.flags.out = "hisnet-pareto";
  CLI::App* cmd = app.add_subcommand(
      "pareto",
      "Ride-roll Pareto fronts: J against the fishhook roll limit for the optimised benchmark "
      "and each candidate (epsilon-constraint, from the design study's optima), their envelope "
      "and the networks that own it");
  add_candidate_options(cmd, c->design);
  add_load_case_options(cmd, c->design.flags.load, c->design.request.names);
  c->cost_flag = cmd->get_option("--cost");
  add_search_options(cmd, c->design);
  cmd->add_option("--objectives", c->objectives,
                  "FIRST,peak_roll: the ride objective over the bump (J = peak |F_R|, or F_L, "
                  "F_tR, F_tL, Delta_R, Delta_L, zdd_s, z_s; --cost rms for its RMS), or "
                  "road:OUTPUT, that output's stationary RMS on the ISO 8608 road (e.g. "
                  "road:zdd_s, the body's acceleration), against the fishhook's peak roll")
      ->capture_default_str();
  c->road_class_flag = cmd->add_option("--road-class", c->road_class,
                                       "ISO 8608 class A..H of the road of --objectives "
                                       "road:OUTPUT")
                           ->capture_default_str();
  c->road_speed_flag = add_field_option(cmd, c->design.request.names, "--road-speed",
                                        "rough_road.speed", c->design.flags.load.cost.road.speed,
                                        "speed on the road of --objectives road:OUTPUT (m/s)");
  cmd->add_option("--points", c->pareto.points,
                  "roll limits of the grid, evenly spaced over --roll-range (r = 1 added when "
                  "missed), [3, 200]")
      ->capture_default_str();
  cmd->add_option("--roll-range", c->roll_range,
                  "LO:HI, the roll limits as multiples of the benchmark's peak roll (default "
                  "0.8:1.2; LO in (0, 1], HI in [1, 10])");
  cmd->add_option("--point-evaluations", c->pareto.point_evaluations,
                  "evaluations per front point (0 = 150 + 100 per variable)")
      ->capture_default_str();
  cmd->add_option("--top", c->top, "sweep only the best K candidates of the study (0 = all)")
      ->capture_default_str();
  DesignRequest& r = c->design.request;
  cmd->add_option("--out", c->design.flags.out, "output folder")->capture_default_str();
  cmd->add_option("--only", r.only, "only these candidate ids, e.g. N12,N17");
  cmd->add_option("--max-candidates", r.max_candidates,
                  "most candidates one run optimises, [1, 1000000]")
      ->capture_default_str();
  cmd->add_flag("--fresh", r.fresh,
                "ignore (delete) the results stored in OUT/runs.jsonl and OUT/fronts.jsonl");
  cmd->add_flag("--json", r.json, "print pareto.json on stdout instead of the summary");
  cmd->add_flag("--no-plots", c->design.flags.no_plots,
                "write the data and pareto.gp but do not run gnuplot");
  cmd->callback([c]() { run(*c); });
}

}  // namespace hisnet::cli
