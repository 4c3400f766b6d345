// Docs that cannot drift: docs/CLI.md is every command's --help verbatim (make cli-docs), and
// every option README.md's command table names exists in that command's --help.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "tests/support/run_command.h"

namespace {

using hisnet::testing::run_hisnet;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// "Usage: /any/path/hisnet ..." -> "Usage: hisnet ..." (as scripts/cli-docs.sh writes it).
std::string normalised_help(const std::string& command) {
  const auto r = run_hisnet(command + " --help");
  EXPECT_EQ(r.exit_code, 0) << command;
  return std::regex_replace(r.output, std::regex("Usage: [^ ]*hisnet"), "Usage: hisnet");
}

// Sections "## hisnet <command>" of docs/CLI.md and the text of their ```text blocks.
std::map<std::string, std::string> documented_help() {
  const std::string doc = read_file(std::string(HISNET_SOURCE_DIR) + "/docs/CLI.md");
  std::map<std::string, std::string> out;
  std::istringstream in(doc);
  std::string line, command, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line.rfind("## hisnet", 0) == 0) {
      command = line.size() > 10 ? line.substr(10) : "";
    } else if (!inside && line == "```text") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      out[command] = block;
    } else if (inside) {
      block += line + "\n";
    }
  }
  return out;
}

std::set<std::string> subcommands() {
  const std::string help = normalised_help("");
  std::set<std::string> out;
  std::istringstream in(help.substr(help.find("Subcommands:")));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    if (words >> first) out.insert(first);
  }
  return out;
}

TEST(CliDocs, TheCommandReferenceIsEveryCommandsHelpVerbatim) {
  const auto docs = documented_help();
  ASSERT_TRUE(docs.count("")) << "docs/CLI.md has no `## hisnet` section";
  EXPECT_EQ(docs.at(""), normalised_help("")) << "docs/CLI.md is stale: run `make cli-docs`";
  const auto commands = subcommands();
  EXPECT_GE(commands.size(), 9u);
  for (const auto& c : commands) {
    ASSERT_TRUE(docs.count(c)) << "docs/CLI.md has no section for `hisnet " << c
                               << "`: run `make cli-docs`";
    EXPECT_EQ(docs.at(c), normalised_help(c))
        << "docs/CLI.md is stale for `hisnet " << c << "`: run `make cli-docs`";
  }
  for (const auto& [c, text] : docs) {
    if (c.empty()) continue;
    EXPECT_TRUE(commands.count(c))
        << "docs/CLI.md documents `hisnet " << c << "`, which does not exist";
  }
}

TEST(CliDocs, EveryOptionTheReadmeNamesExists) {
  const std::string readme = read_file(std::string(HISNET_SOURCE_DIR) + "/README.md");
  std::istringstream in(readme);
  std::string line;
  int checked = 0;
  const std::regex row("^\\| `hisnet ([a-z][a-z-]*)");
  const std::regex flag("--[a-z][a-z0-9-]*");
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const std::string command = m[1];
    const std::string help = normalised_help(command);
    // Only the command cell: up to the first '|' that is not escaped (`\|` inside it).
    std::size_t end = 1;
    while (end < line.size() && !(line[end] == '|' && line[end - 1] != '\\')) ++end;
    const std::string cell = line.substr(0, end);
    for (auto it = std::sregex_iterator(cell.begin(), cell.end(), flag);
         it != std::sregex_iterator(); ++it) {
      const std::string option = it->str();
      EXPECT_NE(help.find(option), std::string::npos)
          << "README.md names `hisnet " << command << " " << option
          << "`, which its --help does not list";
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
