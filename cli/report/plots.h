#pragma once
/// \file
/// Time histories of chosen designs (full simulations of the bump and the fishhook) as CSV,
/// with gnuplot scripts (.gp) that draw them as PNG (pngcairo) and SVG: F_R over the bump and
/// theta over the fishhook (the paper's figures), plus suspension travel Delta_R and tyre force
/// F_tR over the bump. On the full car (docs/MODEL.md §5.8) also braking, and the bump's
/// figures are those of the bump's corner (F_FR, Delta_FR, F_tFR for FR) with pitch over
/// braking. Without gnuplot the CSV and the scripts are still written.

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/load_cases/full_car_load_cases.h"
#include "runtime/models/network_model.h"
#include "runtime/numerics/simulator.h"
#include "runtime/vehicle/cost_evaluator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::cli::report {

/// The load cases of a trace, one CSV each.
enum class TraceCase { kBump, kFishhook, kBraking };

/// One design's responses.
struct Trace {
  std::string key;    ///< column suffix: "benchmark", "optimised_benchmark", "best"
  std::string label;  ///< legend text
  runtime::SimulationResult bump;
  runtime::SimulationResult fishhook;
  /// The full car's only (empty on the half car): braking, and the bump's corner ("FR").
  runtime::SimulationResult braking;
  std::string corner;
  bool full_car() const { return !corner.empty(); }
};

/// Simulates a bound model over both load cases (all outputs). Throws hisnet::InternalError when a
/// simulation is not ok (unstable, non-finite).
Trace simulate_trace(const std::string& key, const std::string& label,
                     const runtime::NetworkModel& model, const runtime::VehicleParameters& vehicle,
                     const std::vector<double>& bound, const runtime::CostOptions& cost);

/// The same for a full-car state space (runtime/vehicle/full_car_port_model.h) over the full
/// car's bump at `corner`, its fishhook and its braking (docs/MODEL.md §5.7), all 16 outputs.
/// Throws hisnet::InternalError when a simulation is not ok.
Trace simulate_full_car_trace(const std::string& key, const std::string& label,
                              const runtime::StateSpace& ss, const runtime::FullCarParameters& car,
                              runtime::full_car::Corner corner, const runtime::CostOptions& cost,
                              const runtime::BrakingOptions& braking);

/// The CSV text of one load case: t_s, then <output>_<key> for every trace and output (SI
/// units).
std::string traces_csv(const std::vector<Trace>& traces, TraceCase which);

struct PlotFiles {
  std::vector<std::filesystem::path> csv, scripts, images;
  bool gnuplot_found = false;
  std::string note;  ///< what was not done and why (empty when everything was drawn)
};

/// Writes bump.csv, fishhook.csv (and, for full-car traces, braking.csv) and the .gp scripts
/// into dir (atomically), then runs gnuplot
/// on each script when `run_gnuplot` and gnuplot is on PATH. The scripts hold no path: gnuplot
/// gets the data file and the image names as arguments (`gnuplot -c NAME.gp DATA PNG SVG`, no
/// shell), labels are written without control characters, so no file name or label can end a
/// quoted string and inject a command. Images are drawn in a private folder (0700) inside dir
/// and renamed into place only when gnuplot succeeds.
PlotFiles write_traces_and_plots(const std::filesystem::path& dir, const std::vector<Trace>& traces,
                                 bool run_gnuplot);

/// One script of a folder to draw: STEM.gp on the data file `data` (a name in the folder).
struct ScriptRun {
  std::string stem;
  std::string data;
};

/// Runs `gnuplot -c dir/STEM.gp dir/DATA PNG SVG` for each script, drawing into a private folder
/// (0700, unpredictable name: no planted file can be written through) and renaming the images
/// into dir (files.images); failures are noted in files.note.
void draw_scripts(const std::string& gnuplot, const std::filesystem::path& dir,
                  const std::vector<ScriptRun>& scripts, PlotFiles& files);

/// A gnuplot single-quoted string: a quote is doubled, control characters (which would end the
/// line, and with it the string) become spaces. Nothing else is special inside single quotes.
std::string gnuplot_quoted(const std::string& s);

/// Absolute path of an executable on PATH, or empty.
std::string find_on_path(const std::string& program);

}  // namespace hisnet::cli::report
