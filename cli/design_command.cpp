#include "cli/design_command.h"

#include "cli/realise_command.h"

#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "cli/model_provider.h"
#include "cli/model_settings.h"
#include "cli/network_input.h"
#include "cli/network_model_argument.h"
#include "cli/report/atomic_file.h"
#include "cli/report/design_report.h"
#include "cli/report/plots.h"
#include "enumeration/catalogue.h"
#include "enumeration/complexity.h"
#include "enumeration/limit_lattice.h"
#include "enumeration/placement.h"
#include "hisnet_design_generated/case_study_host.h"
#include "network/errors.h"
#include "network/netlist.h"
#include "runtime/errors.h"
#include "runtime/models/network_model.h"
#include "study/design_study.h"

namespace hisnet::cli {

namespace fs = std::filesystem;
using study::CandidateResult;
using study::DesignReport;

namespace {

/// The most candidates one study optimises.
constexpr std::uint64_t kMaxCandidates = 500;

struct DesignFlags {
  std::string elements = "R=1,I=1,C=1";
  bool elements_given = false;
  std::vector<std::string> networks;  ///< --network: optimise these instead of an enumeration
  std::string host;
  std::string replace;
  std::string vehicle;
  std::vector<std::string> set;
  std::vector<std::string> bound;
  LoadCaseFlags load;
  int threads = 0;
  std::uint64_t seed = 1;
  int budget = 60000;
  int start_sets = 3;
  double tolerance = 5e-4;
  int max_sets = 24;
  int set_evaluations = 0;
  std::string local = "slsqp";
  int gradient_polish = 0;
  double max_pole = 1e6;
  std::string out = "hisnet-out";
  std::string only;
  bool fresh = false;
  bool bound_benchmark = false;
  bool json = false;
  bool no_plots = false;
  bool physical = false;  ///< also run the physical stage on the best network (issue 6)
  int physical_budget = 1500;
};

// (core field name, command-line flag)
const std::vector<std::pair<std::string, std::string>>& flag_names() {
  static const std::vector<std::pair<std::string, std::string>> names = {
      {"bump.height", "--bump-height"},
      {"bump.length", "--bump-length"},
      {"bump.speed", "--bump-speed"},
      {"bump.start_time", "--bump-start"},
      {"bump.duration", "--bump-duration"},
      {"fishhook.steering_scalar", "--fishhook-scalar"},
      {"fishhook.steering_rate", "--fishhook-rate"},
      {"fishhook.dwell", "--fishhook-dwell"},
      {"fishhook.hold", "--fishhook-hold"},
      {"fishhook.steering_ratio", "--fishhook-steering-ratio"},
      {"fishhook.start_time", "--fishhook-start"},
      {"fishhook.acceleration_limit_g", "--fishhook-limit"},
      {"fishhook.duration", "--fishhook-duration"},
      {"bicycle.speed", "--fishhook-speed"},
      {"simulation step", "--step"},
      {"cost.step", "--step"},
      {"bump sample step h", "--step"},
      {"fishhook sample step h", "--step"},
      {"budget", "--budget"},
      {"start sets", "--start-sets"},
      {"certificate tolerance", "--tolerance"},
      {"max sets", "--max-sets"},
      {"set_evaluations", "--set-evaluations"},
      {"gradient_polish", "--gradient-polish"},
      {"evaluations per start set", "--set-evaluations"},
      {"evaluation cap (budget)", "--budget"},
      {"threads", "--threads"},
      {"max_pole_magnitude", "--max-pole"},
  };
  return names;
}

// "R=1e5:1e11" -> (R, bounds); several items separated by ','.
void apply_bounds(const std::string& text, study::DesignBounds& bounds) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    if (item.empty()) continue;
    const auto eq = item.find('='), colon = item.find(':');
    const auto bad = [&](const std::string& why) {
      return ValueError("--bound " + item + ": " + why +
                        "; expected NAME=LO:HI, e.g. --bound R=1e6:1e10 (NAME is R, I, C, C_A "
                        "or an element name)");
    };
    if (eq == std::string::npos || eq == 0 || colon == std::string::npos || colon < eq) {
      throw bad("malformed");
    }
    const std::string name = item.substr(0, eq);
    double lo = 0, hi = 0;
    try {
      std::size_t used = 0;
      lo = std::stod(item.substr(eq + 1, colon - eq - 1), &used);
      if (used != colon - eq - 1) throw bad("LO is not a number");
      hi = std::stod(item.substr(colon + 1), &used);
      if (used != item.size() - colon - 1) throw bad("HI is not a number");
    } catch (const ValueError&) {
      throw;
    } catch (const std::exception&) {
      throw bad("not numbers");
    }
    try {
      bounds.set(name, {lo, hi});
    } catch (const runtime::OptionError& e) {
      throw ValueError(std::string("--bound: ") + e.what());
    }
  }
}

// Only the case-study placement is supported: the runtime models are the generated half-car
// host with the candidate in series with C_A at R_Aa and R_Ba.
void check_placement(const std::string& host_path, const std::string& replace) {
  const Netlist given = Netlist::read_file(host_path);
  std::vector<std::string> sites = parse_element_list(replace, "--replace");
  const Netlist reference =
      Netlist::parse(kCaseStudyHostNetlist, "specs/hosts/his_single_axle.net");
  for (const auto& s : sites) {
    if (!given.find_element(s)) {
      std::string list;
      for (const auto& e : given.elements()) list += (list.empty() ? "" : ", ") + e.name;
      throw ValueError("--replace " + replace + ": host " + host_path + " has no element '" + s +
                       "'; its elements are " + list);
    }
  }
  std::sort(sites.begin(), sites.end());
  const std::string supported =
      "hisnet design supports only the case-study placement: the accumulator-inlet resistances "
      "R_Aa,R_Ba of specs/hosts/his_single_axle.net, each in series with its accumulator (C_A, "
      "C_B), with pipelines A and B symmetric";
  if (sites != std::vector<std::string>{"R_Aa", "R_Ba"}) {
    throw ValueError(supported + "; --replace " + replace +
                     " names other sites (use hisnet "
                     "enumerate --host ... --replace ... to study other placements symbolically)");
  }
  if (given.to_text() != reference.to_text()) {
    throw ValueError(supported + "; --host " + host_path +
                     " is a different netlist (its elements, nodes, ports or values differ from "
                     "the case-study host); set vehicle and HIS values with --vehicle/--set");
  }
}

// --network NET (repeatable): ids, expressions or one-port netlist files, each in place of the
// accumulator-inlet resistance; report ids are the models' ids (N12, the canonical expression,
// the netlist file's stem) and must be unique.
std::vector<study::DesignCandidate> given_models(const DesignFlags& f) {
  if (f.elements_given || !f.only.empty() || !f.host.empty()) {
    throw ValueError(
        "--network names the candidates itself; it cannot be combined with --elements, --only "
        "or --host");
  }
  std::vector<study::DesignCandidate> out;
  for (const auto& arg : f.networks) {
    NetworkModelArgument m = model_for_network_argument(arg);
    const std::string id = m.model.id();
    if (id == "benchmark" || id == "optimised_benchmark") {
      throw ValueError("--network " + arg +
                       ": the benchmark is always in the study; give candidate networks");
    }
    for (const auto& c : out) {
      if (c.report_id() == id) {
        throw ValueError("--network " + arg + ": the id '" + id +
                         "' is given twice (netlist files are named by their file name)");
      }
    }
    out.push_back({std::move(m.model), id, "", {}});
  }
  return out;
}

std::vector<study::DesignCandidate> candidate_models(const DesignFlags& f) {
  if (!f.networks.empty()) return given_models(f);
  const Complexity content = parse_complexity(f.elements, "--elements");
  EnumerationOptions eo;
  eo.families = FamilyContext::SeriesCompliance;  // the candidate is in series with C_A
  eo.limit = kMaxCandidates;
  const std::uint64_t count = count_networks(content, eo.mode, eo.labelled);
  if (count > kMaxCandidates) {
    throw ValueError("--elements " + f.elements + " has " + std::to_string(count) +
                     " candidate networks; hisnet design optimises at most " +
                     std::to_string(kMaxCandidates) + " in one run");
  }
  const auto list = list_networks(content, eo);
  std::vector<std::string> only;
  if (!f.only.empty()) only = parse_element_list(f.only, "--only");
  for (const auto& id : only) {
    const bool known = std::any_of(list.begin(), list.end(),
                                   [&](const EnumeratedNetwork& e) { return e.id == id; });
    if (!known) {
      throw ValueError("--only " + f.only + ": '" + id + "' is not a candidate of " +
                       content.to_string() + " (ids N1..N" + std::to_string(list.size()) + ")");
    }
  }
  const bool checked_in = content == Complexity{1, 1, 1};
  std::vector<study::DesignCandidate> out;
  int compiled = 0;
  for (const auto& e : list) {
    if (!only.empty() && std::find(only.begin(), only.end(), e.id) == only.end()) continue;
    if (!checked_in && can_compile_models() && compiled++ == 0 && !f.json) {
      std::cerr << "compiling the models of " << content.to_string()
                << " (cached on disk after the first run)...\n";
    }
    // The report id is the enumeration id (a built-in model, found by structure, keeps its
    // own id).
    out.push_back({model_provider().model(e.network, e.id), e.id, e.family_id, {}});
  }
  return out;
}

// The limit lattice of the candidates (enumeration/limit_lattice.h): each candidate is linked to
// the simpler candidates it contains as a limit. Netlists (not series-parallel) get no links.
void attach_limits(std::vector<study::DesignCandidate>& candidates) {
  std::vector<SpNetwork> nets;
  std::vector<std::size_t> index;  // nets[k] is candidates[index[k]]
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    try {
      nets.push_back(parse_sp_network(candidates[i].model.expr()));
      index.push_back(i);
    } catch (const Error&) {
      // a netlist's structure is not a series-parallel expression
    }
  }
  const auto lattice = limit_lattice(nets);
  for (std::size_t k = 0; k < nets.size(); ++k) {
    for (const LimitEdge& e : lattice[k]) {
      candidates[index[k]].limits.push_back(
          {index[e.target], e.element, e.to == ValueLimit::Infinity, e.names});
    }
  }
}

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(const study::DesignProgress& p) {
    if (!enabled_) return;
    constexpr int kWidth = 30;
    const int filled = p.total > 0 ? kWidth * p.done / p.total : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::cerr << "\r[" << bar << "] " << p.done << "/" << p.total;
    if (p.last) std::cerr << "  " << p.last->id << (p.last->reused ? " (reused)" : "") << "     ";
    std::cerr << std::flush;
    if (p.done == p.total) std::cerr << "\n";
  }

 private:
  bool enabled_;
};

void run_design_command(const DesignFlags& f) {
  // Every option is checked before any long work.
  if (f.budget < 10) {
    throw ValueError("--budget " + std::to_string(f.budget) +
                     " is out of range: at least 10 evaluations per candidate (default 60000)");
  }
  if (f.threads < 0 || f.threads > 1024) {
    throw ValueError("--threads " + std::to_string(f.threads) +
                     " is out of range [0, 1024] (0 = every core)");
  }
  const ModelSettings settings = read_model_settings(f.vehicle, f.set);
  if (!settings.element_values.empty()) {
    const auto& name = settings.element_values.begin()->first;
    throw ValueError("--set " + name +
                     ": not a vehicle parameter; hisnet design optimises the "
                     "element values (change their ranges with --bound " +
                     name + "=LO:HI)");
  }
  study::DesignOptions o;
  try {
    o.cost = load_case_options(f.load);
    apply_bounds(
        [&] {
          std::string all;
          for (const auto& b : f.bound) all += (all.empty() ? "" : ",") + b;
          return all;
        }(),
        o.bounds);
    o.budget = f.budget;
    o.bound_benchmark = f.bound_benchmark;
    o.start_sets = f.start_sets;
    o.tolerance = f.tolerance;
    o.max_sets = f.max_sets;
    o.set_evaluations = f.set_evaluations;
    o.optimizer.local = f.local == "cobyla"  ? optimization::LocalAlgorithm::kCobyla
                        : f.local == "ccsaq" ? optimization::LocalAlgorithm::kCcsaq
                                             : optimization::LocalAlgorithm::kSlsqp;
    o.gradient_polish = f.gradient_polish;
    o.seed = f.seed;
    o.threads = f.threads;
    o.max_pole_magnitude = f.max_pole;
    o.validate();
  } catch (const runtime::OptionError& e) {
    throw ValueError(with_flag_names(e.what()));
  }
  if (!f.host.empty() || !f.replace.empty()) {
    if (f.host.empty() || f.replace.empty()) {
      throw ValueError(
          "--host and --replace go together (e.g. --host "
          "specs/hosts/his_single_axle.net --replace R_Aa,R_Ba)");
    }
    check_placement(f.host, f.replace);
  }
  const fs::path out(f.out);
  report::ensure_writable_directory(out, "--out");
  std::vector<study::DesignCandidate> cands = candidate_models(f);
  attach_limits(cands);

  const fs::path log_path = out / "runs.jsonl";
  if (f.fresh) fs::remove(log_path);
  study::ResultStore log(log_path.string(), study::kDesignResultFormat);
  if (log.skipped_lines() > 0 && !f.json) {
    std::cerr << "note: skipped " << log.skipped_lines() << " unreadable line(s) of "
              << log_path.string() << " (an interrupted write)\n";
  }
  if (log.older_format_lines() > 0 && !f.json) {
    std::cerr << "note: " << log.older_format_lines() << " line(s) of " << log_path.string()
              << " come from an older result format and are recomputed (--fresh clears them)\n";
  }
  ProgressBar bar(::isatty(STDERR_FILENO) == 1);
  std::mutex mutex;
  const runtime::NetworkModel bench = runtime::NetworkModel::find_builtin("benchmark");
  const DesignReport r =
      study::run_design(bench, cands, settings.vehicle, o, &log,
                               [&](const study::DesignProgress& p) { bar.update(p); });

  // Time histories of the best candidate against both benchmarks.
  std::vector<report::Trace> traces;
  traces.push_back(report::simulate_trace("benchmark", "benchmark", bench, settings.vehicle,
                                          study::bound_values(bench, r.benchmark), o.cost));
  if (r.optimised_benchmark.feasible) {
    traces.push_back(report::simulate_trace(
        "optimised_benchmark", "optimised benchmark", bench, settings.vehicle,
        study::bound_values(bench, r.optimised_benchmark), o.cost));
  }
  report::StudyContext ctx;
  ctx.elements = f.networks.empty() ? parse_complexity(f.elements, "--elements").to_string()
                                    : "the networks given with --network";
  ctx.host = f.host;
  if (!f.replace.empty()) ctx.sites = parse_element_list(f.replace, "--replace");
  ctx.out_dir = out.string();
  if (r.best) {
    const CandidateResult& b = r.candidates[*r.best];
    // An optimum at a limit (an element at 0 or inf) is simulated as that simpler network.
    const std::size_t k = study::realising_candidate(r, *r.best);
    const runtime::NetworkModel& m = cands[k].model;
    ctx.best_trace_label = "best: " + b.id + " " + b.expr +
                           (k != *r.best ? " (= " + r.candidates[k].id + ")" : std::string());
    traces.push_back(report::simulate_trace("best", ctx.best_trace_label, m, settings.vehicle,
                                            study::bound_values(m, r.candidates[k]),
                                            o.cost));
  }
  const report::PlotFiles plots = report::write_traces_and_plots(out, traces, !f.no_plots);
  ctx.plot_note = plots.note;
  ctx.files = {"report.json", "report.md", "runs.jsonl"};
  for (const auto* list : {&plots.csv, &plots.scripts, &plots.images}) {
    for (const auto& p : *list) ctx.files.push_back(p.filename().string());
  }
  nlohmann::ordered_json j = report::report_json(r, ctx);
  if (f.physical) {
    if (!r.best) throw runtime::OptionError("--physical: no feasible candidate to realise");
    // An optimum at a limit is realised as that simpler network.
    const CandidateResult& b = r.candidates[study::realising_candidate(r, *r.best)];
    PhysicalStageRequest request;
    request.network = b.expr;
    request.linear_values = b.values;
    request.vehicle = settings.vehicle;
    request.out_dir = out;
    request.budget = f.physical_budget;
    request.seed = f.seed;
    if (!f.json) std::cerr << "physical stage: realising " << b.id << " (" << b.expr << ")...\n";
    j["physical"] = run_physical_stage_for_design(request);
  }
  report::write_file_atomically(out / "report.json", j.dump(2) + "\n");
  report::write_file_atomically(out / "report.md", report::report_markdown(r, ctx));
  if (f.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << report::ranked_table(r);
  std::cout << "\nwrote " << (out / "report.json").string() << ", report.md, runs.jsonl, "
            << plots.csv.size() << " CSV, " << plots.scripts.size() << " gnuplot scripts, "
            << plots.images.size() << " images (" << r.reused << " results reused, "
            << fmt::format("{:.1f}", r.seconds) << " s on " << r.threads
            << (r.threads == 1 ? " thread)\n" : " threads)\n");
  if (!plots.note.empty()) std::cout << "note: " << plots.note << "\n";
}

}  // namespace

std::string with_flag_names(const std::string& message) {
  for (const auto& [field, flag] : flag_names()) {
    if (message.rfind(field + " ", 0) == 0) return flag + message.substr(field.size());
  }
  return message;
}

void add_load_case_options(CLI::App* cmd, LoadCaseFlags& f) {
  auto& b = f.cost.bump;
  auto& h = f.cost.fishhook;
  cmd->add_option("--bump-height", b.height, "bump height h_b (m)")->capture_default_str();
  cmd->add_option("--bump-length", b.length, "bump length L_b (m)")->capture_default_str();
  cmd->add_option("--bump-speed", b.speed, "vehicle speed over the bump (m/s)")
      ->capture_default_str();
  cmd->add_option("--bump-wheel", f.wheel, "wheel that crosses the bump")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  cmd->add_option("--bump-start", b.start_time, "time the wheel reaches the bump (s)")
      ->capture_default_str();
  cmd->add_option("--bump-duration", b.duration, "bump simulation window (s)")
      ->capture_default_str();
  cmd->add_option("--fishhook-scalar", h.steering_scalar,
                  "NHTSA steering scalar SS (amplitude = SS x delta_0.3g)")
      ->capture_default_str();
  cmd->add_option("--fishhook-dwell", h.dwell, "dwell at the first steer (s)")
      ->capture_default_str();
  cmd->add_option("--fishhook-hold", h.hold, "hold at the counter-steer (s)")
      ->capture_default_str();
  cmd->add_option("--fishhook-rate", h.steering_rate, "handwheel rate (deg/s)")
      ->capture_default_str();
  cmd->add_option("--fishhook-speed", h.vehicle.speed, "manoeuvre speed (m/s)")
      ->capture_default_str();
  cmd->add_option("--fishhook-limit", h.acceleration_limit_g,
                  "lateral acceleration limit (g, tyre saturation)")
      ->capture_default_str();
  cmd->add_option("--fishhook-steering-ratio", h.steering_ratio, "handwheel / road-wheel angle")
      ->capture_default_str();
  cmd->add_option("--fishhook-start", h.start_time, "time the steering starts (s)")
      ->capture_default_str();
  cmd->add_option("--fishhook-duration", h.duration, "fishhook simulation window (s)")
      ->capture_default_str();
  cmd->add_option("--step", f.cost.step, "simulation step h (s)")->capture_default_str();
  cmd->add_option("--cost", f.norm, "J = peak |F_R| or RMS F_R over the bump")
      ->check(CLI::IsMember({"peak", "rms"}))
      ->capture_default_str();
}

runtime::CostOptions load_case_options(const LoadCaseFlags& f) {
  runtime::CostOptions c = f.cost;
  c.bump.wheel = f.wheel == "left" ? runtime::Wheel::kLeft : runtime::Wheel::kRight;
  c.norm = f.norm == "rms" ? runtime::CostNorm::kRms : runtime::CostNorm::kPeak;
  try {
    c.bump.validate();
    c.fishhook.validate();
    c.fishhook.vehicle.validate();
  } catch (const runtime::OptionError& e) {
    throw ValueError(with_flag_names(e.what()));
  }
  if (!(std::isfinite(c.step) && c.step > 0 && c.step <= 0.1)) {
    throw ValueError("--step = " + std::to_string(c.step) + " is out of range (0, 0.1] (s)");
  }
  return c;
}

void add_design_command(CLI::App& app) {
  auto f = std::make_shared<DesignFlags>();
  CLI::App* cmd = app.add_subcommand(
      "design",
      "Optimise every candidate network at the accumulator inlet (default: the R=1,I=1,C=1 case "
      "study) against the benchmark and the optimised benchmark; writes reports and plots");
  cmd->add_option("--network", f->networks,
                  "optimise this network instead of an enumeration (repeatable): an id such as "
                  "N12, an expression such as 'C | (R + I)', or a netlist file FILE.net with one "
                  "port (any two-terminal network)");
  cmd->add_option("--elements", f->elements, "element content of the candidates")
      ->capture_default_str()
      ->each([f](const std::string&) { f->elements_given = true; });
  cmd->add_option("--host", f->host,
                  "host netlist (only the case-study host specs/hosts/his_single_axle.net)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--replace", f->replace, "host elements to replace (only R_Aa,R_Ba)");
  cmd->add_option("--vehicle", f->vehicle, "JSON file overriding vehicle/HIS parameters");
  cmd->add_option("--set", f->set, "vehicle parameters NAME=VALUE,... (docs/MODEL.md names)");
  cmd->add_option("--bound", f->bound,
                  "search bounds NAME=LO:HI,... (R, I, C, C_A or an element name; defaults R "
                  "1e5:1e11, I 1e3:1e10, C 1e-13:1e-7, C_A 5e-11:2e-9)");
  add_load_case_options(cmd, f->load);
  cmd->add_option("--threads", f->threads, "worker threads (0 = every core)")
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "global seed (each candidate's seed derives from it)")
      ->capture_default_str();
  cmd->add_option("--budget", f->budget,
                  "cap on the evaluations of one candidate over all its start sets (>= 10); the "
                  "search stops earlier when the candidate is certified")
      ->capture_default_str();
  cmd->add_flag("--bound-benchmark", f->bound_benchmark,
                "apply --bound to the optimised benchmark too (default: it keeps the default "
                "ranges, so the improvements are measured against a fully optimised reference)");
  cmd->add_option("--start-sets", f->start_sets,
                  "independent start sets that must reach the same optimum for a candidate to be "
                  "certified, [1, 100]")
      ->capture_default_str();
  cmd->add_option("--tolerance", f->tolerance,
                  "relative agreement of the start sets for the certificate, (0, 0.1]")
      ->capture_default_str();
  cmd->add_option("--max-sets", f->max_sets,
                  "independent start sets run at most per candidate, [start sets, 1000]")
      ->capture_default_str();
  cmd->add_option("--local", f->local,
                  "local solver of the start sets: slsqp (default) or ccsaq on exact gradients "
                  "from the generated Jacobians, or cobyla (derivative-free; docs/DESIGN.md)")
      ->check(CLI::IsMember({"cobyla", "slsqp", "ccsaq"}))
      ->capture_default_str();
  cmd->add_option("--gradient-polish", f->gradient_polish,
                  "evaluations of an exact-gradient LD_SLSQP polish ending every start set, for "
                  "--local cobyla, [0, 10000] (0: none)")
      ->capture_default_str();
  cmd->add_option("--set-evaluations", f->set_evaluations,
                  "evaluations of one start set (0 = 300 + 250 per variable)")
      ->capture_default_str();
  cmd->add_option("--max-pole", f->max_pole,
                  "points with a pole faster than this (rad/s) are infeasible (numerically "
                  "unreliable)")
      ->capture_default_str();
  cmd->add_option("--out", f->out, "output folder")->capture_default_str();
  cmd->add_option("--only", f->only, "optimise only these candidate ids, e.g. N12,N17");
  cmd->add_flag("--fresh", f->fresh, "ignore (delete) the results stored in OUT/runs.jsonl");
  cmd->add_flag("--json", f->json, "print report.json on stdout instead of the table");
  cmd->add_flag("--no-plots", f->no_plots, "write the CSV and .gp scripts but do not run gnuplot");
  cmd->add_flag("--physical", f->physical,
                "also realise the best network with physical parts (orifice, pipe, dual-spring "
                "device) in the nonlinear model and re-optimise (report.json gains \"physical\")");
  cmd->add_option("--physical-budget", f->physical_budget,
                  "cost evaluations per physical optimisation")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->callback([f]() { run_design_command(*f); });
}

}  // namespace hisnet::cli
