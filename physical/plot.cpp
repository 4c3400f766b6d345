#include "physical/plot.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hisnet::physical {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "''";
    else
      out += c;
  }
  return out + "'";
}

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "'\\''";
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

void write_panels(std::ostream& gp, const std::string& data, const std::string& title,
                  const std::vector<PlotPanel>& panels) {
  gp << "set multiplot layout " << panels.size() << ",1 title " << quoted(title) << "\n";
  int index = 0;
  for (const auto& p : panels) {
    gp << "set title " << quoted(p.title) << "\nset xlabel " << quoted(p.xlabel) << "\nset ylabel "
       << quoted(p.ylabel) << "\nset grid\nset key below\n"
       << (p.log_y ? "set logscale y\n" : "unset logscale y\n");
    gp << "plot ";
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      gp << (s ? ", " : "") << quoted(data) << " index " << index++ << " using 1:2 with "
         << p.series[s].style << " lw 1.5 title " << quoted(p.series[s].title);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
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
    std::ofstream csv(f.csv), dat(data);
    if (!csv || !dat) throw std::runtime_error("cannot write plot data " + f.csv.string());
    csv.precision(10);
    dat.precision(10);
    csv << "panel,series,x,y\n";
    for (const auto& p : panels)
      for (const auto& s : p.series) {
        dat << "# " << p.title << " / " << s.title << "\n";
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
          csv << csv_field(p.title) << "," << csv_field(s.title) << "," << s.x[i] << "," << s.y[i]
              << "\n";
          dat << s.x[i] << " " << s.y[i] << "\n";
        }
        dat << "\n\n";
      }
  }
  const int height = 300 * static_cast<int>(panels.size()) + 60;
  {
    std::ofstream gp(f.script);
    if (!gp) throw std::runtime_error("cannot write plot script " + f.script.string());
    gp << "# " << title << " (data: " << data.filename().string()
       << ", CSV: " << f.csv.filename().string() << ")\n";
    gp << "set terminal pngcairo size 900," << height << " noenhanced\n";
    gp << "set output " << quoted(f.png.string()) << "\n";
    write_panels(gp, data.string(), title, panels);
    gp << "set terminal svg size 900," << height << " noenhanced\n";
    gp << "set output " << quoted(f.svg.string()) << "\n";
    write_panels(gp, data.string(), title, panels);
    gp << "unset output\n";
  }
  const std::string command = "gnuplot " + shell_quoted(f.script.string()) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    f.message = "could not start gnuplot";
    return f;
  }
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  if (status != 0) {
    f.message = "gnuplot failed (status " + std::to_string(status) + "): " + output;
    return f;
  }
  f.rendered = std::filesystem::exists(f.png) && std::filesystem::exists(f.svg);
  if (!f.rendered) f.message = "gnuplot wrote no PNG/SVG: " + output;
  return f;
}

}  // namespace hisnet::physical
