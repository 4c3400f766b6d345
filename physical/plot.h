#pragma once
/// \file
/// Plots as data + gnuplot script + rendered PNG and SVG (docs/PEER_LESSONS.md §10: gnuplot
/// 5.4, pngcairo/svg). Every plot also writes its data as CSV (long format: panel, series, x, y)
/// so the numbers behind a figure are always available. Rendering needs `gnuplot` on PATH; when
/// it is missing or fails, the data and script are still written and PlotFiles says why.

#include <filesystem>
#include <string>
#include <vector>

namespace hisnet::physical {

struct PlotSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  std::string style = "lines";  ///< gnuplot "with" style: lines, points, linespoints
};

struct PlotPanel {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::vector<PlotSeries> series;
  bool log_y = false;  ///< logarithmic y axis
};

struct PlotFiles {
  std::filesystem::path csv, script, png, svg;
  bool rendered = false;
  std::string message;  ///< why rendering failed (empty when rendered)
};

/// Writes <dir>/<stem>.csv, .dat, .gp (each atomically, support/safe_file.h), and renders .png
/// and .svg (panels stacked vertically) by running `gnuplot -c <stem>.gp DATA PNG SVG` without a
/// shell: the script names no path and its labels hold no control characters, so no file name
/// or title can inject a gnuplot command. The images are drawn in a private folder and renamed
/// into place. Throws std::runtime_error when the files cannot be written.
PlotFiles write_plot(const std::filesystem::path& dir, const std::string& stem,
                     const std::string& title, const std::vector<PlotPanel>& panels);

}  // namespace hisnet::physical
