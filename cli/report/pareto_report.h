#pragma once
/// \file
/// The written outputs of `hisnet pareto` (docs/DESIGN.md, "Pareto fronts"): pareto.json (every
/// front, the envelope and the Pareto-optimal designs), one CSV per front (fronts/ID.csv),
/// envelope.csv, report.md, and a gnuplot figure of all fronts with the envelope highlighted
/// (pareto.gp on pareto_plot.dat; PNG and SVG when gnuplot runs). Every file is written
/// atomically.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/report/plots.h"
#include "study/pareto_study.h"

namespace hisnet::cli::report {

/// The CSV column of J in its unit: "J_N", "J_m" or "J_m_s2" (for "N", "m", "m/s^2").
std::string j_column(const std::string& unit);
/// A front's CSV: roll_ratio, roll_limit_deg, J_<unit>, peak_roll_deg, feasible, source, then
/// one column per parameter (SI).
std::string front_csv(const study::ParetoFront& front, const std::string& unit);
/// roll_ratio, roll_limit_deg, J_<unit>, owner.
std::string envelope_csv(const std::vector<study::EnvelopePoint>& envelope,
                         const std::string& unit);
/// The fronts and then the envelope as gnuplot data blocks (two blank lines apart, x = roll
/// limit in deg, y = J in N; infeasible points left out).
std::string pareto_plot_data(const study::ParetoReport& report);
/// The script: ARG1 the data, ARG2/ARG3 the PNG and SVG.
std::string pareto_script(const study::ParetoReport& report);
/// report.md: the envelope and its owners, and each front at its tightest, the benchmark's and
/// its loosest roll limit.
std::string pareto_markdown(const study::ParetoReport& report);
/// A file stem for a report id ([A-Za-z0-9_-], anything else '_').
std::string file_stem(const std::string& id);

/// What was written.
struct ParetoFiles {
  std::vector<std::filesystem::path> written;
  PlotFiles plots;
};

/// Writes everything into dir (which exists); runs gnuplot when `run_gnuplot` and it is on PATH.
ParetoFiles write_pareto_outputs(const std::filesystem::path& dir,
                                 const study::ParetoReport& report, bool run_gnuplot);

}  // namespace hisnet::cli::report
