// `hisnet bound`: the files it writes, the bound beside the network, and its option errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::testing::run_hisnet;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hisnet-bound-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

TEST(BoundCommand, WritesTheBoundBesideTheBestNetworkAndRefusesABadDegree) {
  const fs::path dir = fresh_dir("bound");
  const auto r = run_hisnet(
      "bound --degree 1 --only N3,N7 --budget 300 --bound-evaluations 300 "
      "--threads 2 --seed 3 --no-plots --out " +
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"bound.json", "report.md", "bode.csv", "bound.gp", "runs.jsonl"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const json b = read_json(dir / "bound.json");
  EXPECT_EQ(b["options"]["degree"], 1);
  ASSERT_TRUE(b["J_bound"].is_number()) << b.dump(2);
  ASSERT_TRUE(b["network"]["J"].is_number()) << b.dump(2);
  EXPECT_LE(b["J_bound"].get<double>(), b["network"]["J"].get<double>() * (1 + 1e-12));
  EXPECT_LE(b["storage_violation"].get<double>(), 1e-12);
  EXPECT_EQ(b["families"].size(), 2u);
  const auto bad = run_hisnet("bound --degree 5 --only N7 --no-plots --out " + dir.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--degree: 5 is out of range [1, 4]"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

}  // namespace
