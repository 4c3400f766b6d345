// physical::write_plot cannot be made to run a command (issue 12): no path in the script, no
// control character in a label, gnuplot started without a shell.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "physical/plot.h"

namespace hisnet::physical {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("hisnet-plot-files-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(PlotFiles, ANewlineInTheFolderOrATitleRunsNoGnuplotCommand) {
  const fs::path base = fresh_dir("inject");
  const fs::path marker = base / "pwned";
  const std::string payload = "\n!touch " + marker.string() + "\n#";
  const fs::path dir = base / ("out" + payload);
  PlotPanel panel;
  panel.title = "panel" + payload;
  panel.xlabel = "x";
  panel.ylabel = "y";
  panel.series.push_back({"series" + payload, {0.0, 1.0, 2.0}, {1.0, 2.0, 1.5}});
  const PlotFiles f = write_plot(dir, "fig", "title" + payload, {panel});
  EXPECT_FALSE(fs::exists(marker)) << "gnuplot ran the injected command";
  std::ifstream in(f.script);
  int lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    EXPECT_FALSE(!line.empty() && line[0] == '!') << line;
    EXPECT_FALSE(line.rfind("touch", 0) == 0) << line;
  }
  EXPECT_GT(lines, 5);
  if (!f.rendered) GTEST_SKIP() << "gnuplot did not draw: " << f.message;
  EXPECT_TRUE(fs::exists(dir / "fig.png"));
  EXPECT_TRUE(fs::exists(dir / "fig.svg"));
  // Only the data, the script and the images: the private drawing folder is gone.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 5);
  fs::remove_all(base);
}

TEST(PlotFiles, APlantedSymlinkAtAnOutputNameIsReplacedNotWrittenThrough) {
  const fs::path dir = fresh_dir("symlink");
  std::ofstream(dir / "victim") << "precious\n";
  for (const char* name : {"fig.csv", "fig.dat", "fig.gp", "fig.png", "fig.svg"}) {
    fs::create_symlink(dir / "victim", dir / name);
  }
  PlotPanel panel;
  panel.series.push_back({"s", {0.0, 1.0}, {1.0, 2.0}});
  write_plot(dir, "fig", "t", {panel});
  std::ifstream in(dir / "victim");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "precious\n");
  EXPECT_FALSE(fs::is_symlink(dir / "fig.csv"));
  EXPECT_FALSE(fs::is_symlink(dir / "fig.gp"));
}

}  // namespace
}  // namespace hisnet::physical
