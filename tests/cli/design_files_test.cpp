// Files and faults of `hisnet design` and `hisnet bench` (issue 12): no command injection through
// gnuplot, no write through a planted symlink, one study per folder, runs.jsonl not believed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/folder_lock.h"
#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::testing::run_hisnet;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hisnet-files-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A shell word: single-quoted (newlines included).
std::string sq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

const char* kBridge = "R1 a b 1e8\nR2 a c 2e8\nC5 b c 1e-10\nR3 b 0 2e8\nI4 c 0 1e6\nport P a\n";

TEST(DesignFiles, ANewlineInTheNetlistAndOutputPathsRunsNoGnuplotCommand) {
  const fs::path base = fresh_dir("gnuplot");
  const fs::path marker = base / "pwned";
  const fs::path d = base / ("d\n!touch " + marker.string() + "\n#");
  fs::create_directories(d);
  std::ofstream(d / "bridge.net") << kBridge;
  const fs::path out = d / "out";
  fs::create_directories(out);
  // Planted symlinks at the names an older hisnet wrote through.
  std::ofstream(base / "victim") << "precious\n";
  fs::create_symlink(base / "victim", out / "bump_F_R.png.tmp");
  fs::create_symlink(base / "victim", out / "report.json");
  const auto r = run_hisnet("design --network " + sq((d / "bridge.net").string()) +
                            " --budget 20 --threads 2 --seed 3 --out " + sq(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(marker)) << "gnuplot ran the injected command";
  EXPECT_EQ(slurp(base / "victim"), "precious\n");
  EXPECT_FALSE(fs::is_symlink(out / "report.json"));
  int scripts = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().extension() != ".gp") continue;
    ++scripts;
    // The netlist's path reaches the legend, its newlines as spaces inside a quoted string:
    // no line starts a shell command.
    for (const std::string& line : lines_of(e.path())) {
      const std::size_t start = line.find_first_not_of(' ');
      EXPECT_NE(line[start], '!') << e.path() << ": " << line;
      EXPECT_NE(line.compare(start, 5, "touch"), 0) << e.path() << ": " << line;
    }
  }
  EXPECT_EQ(scripts, 4);
  EXPECT_TRUE(fs::exists(out / "bump_F_R.png")) << r.output;
  fs::remove_all(base);
}

TEST(DesignFiles, ASecondStudyOnTheSameFolderIsRefusedAtOnce) {
  const fs::path dir = fresh_dir("lock");
  std::string error;
  const auto held = hisnet::support::FolderLock::try_lock(dir, error);
  ASSERT_TRUE(held) << error;
  const auto r = run_hisnet("design --only N4 --budget 20 --no-plots --out " + sq(dir.string()));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("another hisnet run is using this folder"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));
  fs::remove_all(dir);
}

TEST(DesignFiles, AForgedLineOfRunsJsonlIsReportedRecomputedAndCompactedAway) {
  const fs::path dir = fresh_dir("forged");
  const std::string args =
      "design --only N4,N7 --budget 30 --threads 2 --seed 3 --no-plots --out " + sq(dir.string());
  const auto first = run_hisnet(args);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  std::vector<std::string> lines = lines_of(dir / "runs.jsonl");
  double J = 0.0;
  std::size_t forged_line = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    json j = json::parse(lines[i]);
    if (j["id"] != "N7") continue;
    J = j["J"].get<double>();
    j["J"] = J / 10;  // the checksum is left as it was
    lines[i] = j.dump();
    forged_line = i + 1;
  }
  ASSERT_GT(forged_line, 0u);
  {
    std::ofstream out(dir / "runs.jsonl", std::ios::trunc);
    for (const auto& l : lines) out << l << "\n";
  }
  const auto second = run_hisnet(args);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("line " + std::to_string(forged_line) + ": checksum mismatch"),
            std::string::npos)
      << second.output;
  const json report = json::parse(slurp(dir / "report.json"));
  for (const auto& c : report["candidates"]) {
    if (c["id"] == "N7") {
      EXPECT_DOUBLE_EQ(c["J"].get<double>(), J);
    }
  }
  EXPECT_EQ(lines_of(dir / "runs.jsonl").size(), lines.size());  // the forged line is gone
  const auto third = run_hisnet(args);
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_EQ(third.output.find("cannot be trusted"), std::string::npos) << third.output;
  fs::remove_all(dir);
}

TEST(BenchFiles, ExportModelToAnUnwritablePathFailsNamingIt) {
  const auto r = run_hisnet("bench --export-model /proc/nope/x.json");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("/proc/nope/x.json"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
}

}  // namespace
