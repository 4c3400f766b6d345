#include "physical/plot.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/run_program.h"
#include "support/safe_file.h"

namespace hisnet::physical {
namespace {

// gnuplot single-quoted string: a quote doubled, control characters (which would end the line
// and the string with it) replaced by spaces.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : support::without_control_characters(text)) {
    if (c == '\'')
      out += "''";
    else
      out += c;
  }
  return out + "'";
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_panels(std::ostream& gp, const std::string& title,
                  const std::vector<PlotPanel>& panels) {
  gp << "set multiplot layout " << panels.size() << ",1 title " << quoted(title) << "\n";
  int index = 0;
  for (const auto& p : panels) {
    gp << "set title " << quoted(p.title) << "\nset xlabel " << quoted(p.xlabel) << "\nset ylabel "
       << quoted(p.ylabel) << "\nset grid\nset key below\n"
       << (p.log_y ? "set logscale y\n" : "unset logscale y\n");
    gp << "plot ";
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      gp << (s ? ", " : "") << "data index " << index++ << " using 1:2 with " << p.series[s].style
         << " lw 1.5 title " << quoted(p.series[s].title);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
}

// Absolute path of gnuplot on PATH, or "".
std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::string p = dir + "/gnuplot";
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

// Draws `script` into a private folder inside dir and renames the images over f.png, f.svg.
void render(const std::filesystem::path& dir, const std::filesystem::path& data, PlotFiles& f) {
  std::string error;
  const std::filesystem::path work = support::create_private_directory(dir, "hisnet-plot", error);
  if (work.empty()) {
    f.message = error;
    return;
  }
  const std::filesystem::path png = work / f.png.filename(), svg = work / f.svg.filename();
  const std::filesystem::path log = work / "gnuplot.log";
  const int log_fd =
      ::open(log.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  const std::string gnuplot = find_gnuplot();
  const int status = gnuplot.empty()
                         ? -1
                         : support::run_program({gnuplot, "-c", f.script.string(), data.string(),
                                                 png.string(), svg.string()},
                                                log_fd);
  if (log_fd >= 0) ::close(log_fd);
  std::string output;
  {
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    output = text.str();
  }
  if (gnuplot.empty()) {
    f.message = "could not start gnuplot (not found on PATH)";
  } else if (status != 0) {
    f.message = "gnuplot failed (status " + std::to_string(status) + "): " + output;
  } else if (!std::filesystem::exists(png) || !std::filesystem::exists(svg)) {
    f.message = "gnuplot wrote no PNG/SVG: " + output;
  } else if (!support::replace_file(png, f.png, error) ||
             !support::replace_file(svg, f.svg, error)) {
    f.message = error;
  } else {
    f.rendered = true;
  }
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
}

void write_or_throw(const std::filesystem::path& path, const std::string& content) {
  std::string error;
  if (!support::write_file_atomically(path, content, error)) throw std::runtime_error(error);
}

}  // namespace

PlotFiles write_plot(const std::filesystem::path& dir, const std::string& stem,
                     const std::string& title, const std::vector<PlotPanel>& panels) {
  std::filesystem::create_directories(dir);
  PlotFiles f;
  f.csv = dir / (stem + ".csv");
  f.script = dir / (stem + ".gp");
  f.png = dir / (stem + ".png");
  f.svg = dir / (stem + ".svg");
  const auto data = dir / (stem + ".dat");
  {
    std::ostringstream csv, dat;
    csv.precision(10);
    dat.precision(10);
    csv << "panel,series,x,y\n";
    for (const auto& p : panels)
      for (const auto& s : p.series) {
        dat << "# " << support::without_control_characters(p.title + " / " + s.title) << "\n";
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
          csv << csv_field(p.title) << "," << csv_field(s.title) << "," << s.x[i] << "," << s.y[i]
              << "\n";
          dat << s.x[i] << " " << s.y[i] << "\n";
        }
        dat << "\n\n";
      }
    write_or_throw(f.csv, csv.str());
    write_or_throw(data, dat.str());
  }
  const int height = 300 * static_cast<int>(panels.size()) + 60;
  {
    // No path in the script: the data and the images are ARG1..ARG3 (gnuplot -c), defaulting
    // to the names in this folder when it is run by hand.
    std::ostringstream gp;
    gp << "# " << support::without_control_characters(title)
       << " (data: " << data.filename().string() << ", CSV: " << f.csv.filename().string() << ")\n";
    gp << "data = ARGC >= 1 ? ARG1 : " << quoted(data.filename().string()) << "\n";
    gp << "png = ARGC >= 2 ? ARG2 : " << quoted(f.png.filename().string()) << "\n";
    gp << "svg = ARGC >= 3 ? ARG3 : " << quoted(f.svg.filename().string()) << "\n";
    gp << "set terminal pngcairo size 900," << height << " noenhanced\n";
    gp << "set output png\n";
    write_panels(gp, title, panels);
    gp << "set terminal svg size 900," << height << " noenhanced\n";
    gp << "set output svg\n";
    write_panels(gp, title, panels);
    gp << "unset output\n";
    write_or_throw(f.script, gp.str());
  }
  render(dir, data, f);
  return f;
}

}  // namespace hisnet::physical
