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

std::string run_command(const std::vector<std::string>& args) {
  static std::mutex one_at_a_time;  // std::cout is process-wide
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  CLI::App app{cli::kProgramDescription, "hisnet"};
  cli::add_all_commands(app);
  for (const auto& a : args) {
    if (a.find('\0') != std::string::npos) {
      throw ValueError("run: an argument contains a NUL character");
    }
  }
  std::vector<std::string> argv_text{"hisnet"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  CapturedStdout captured;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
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
