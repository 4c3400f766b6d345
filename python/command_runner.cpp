#include "python/command_runner.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <mutex>
#include <sstream>

#include "cli/commands.h"
#include "network/errors.h"

namespace hisnet::python {

namespace {

// Restores std::cout's buffer on every way out.
class CapturedStdout {
 public:
  CapturedStdout() : old_(std::cout.rdbuf(text_.rdbuf())) {}
  ~CapturedStdout() { std::cout.rdbuf(old_); }
  CapturedStdout(const CapturedStdout&) = delete;
  CapturedStdout& operator=(const CapturedStdout&) = delete;
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::streambuf* old_;
};

}  // namespace

void parse_arguments(CLI::App& app, const std::string& what, const std::vector<std::string>& args) {
  std::vector<std::string> text{what};
  for (const auto& a : args) {
    if (a.find('\0') != std::string::npos) {
      throw ValueError(what + ": an argument contains a NUL character");
    }
    text.push_back(a);
  }
  std::vector<char*> argv;
  for (auto& a : text) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
}

std::string run_command(const std::vector<std::string>& args) {
  static std::mutex one_at_a_time;  // std::cout is process-wide
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  CLI::App app{cli::kProgramDescription, "hisnet"};
  cli::add_all_commands(app);
  CapturedStdout captured;
  try {
    parse_arguments(app, "run", args);
  } catch (const CLI::CallForHelp&) {
    for (CLI::App* sub : app.get_subcommands()) return sub->help();
    return app.help();
  } catch (const CLI::CallForAllHelp&) {
    for (CLI::App* sub : app.get_subcommands()) return sub->help("", CLI::AppFormatMode::All);
    return app.help("", CLI::AppFormatMode::All);
  }
  return captured.text();
}

}  // namespace hisnet::python
