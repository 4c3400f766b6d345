#include "runtime/jit/process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>

namespace hisnet::runtime::jit {
namespace {

TEST(RunProcess, CapturesStdoutAndStderr) {
  const ProcessResult r = run_process({"sh", "-c", "echo out; echo err >&2; exit 3"}, 10);
  EXPECT_TRUE(r.started);
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_FALSE(r.succeeded());
  EXPECT_NE(r.output.find("out\n"), std::string::npos);
  EXPECT_NE(r.output.find("err\n"), std::string::npos);
}

TEST(RunProcess, PassesArgumentsWithoutAShell) {
  const std::string marker = ::testing::TempDir() + "hisnet-no-shell-" + std::to_string(::getpid());
  const ProcessResult r = run_process({"echo", "$(touch " + marker + ")", "a;b", "*"}, 10);
  ASSERT_TRUE(r.succeeded());
  EXPECT_EQ(r.output, "$(touch " + marker + ") a;b *\n");
  EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST(RunProcess, ReportsAMissingProgram) {
  const ProcessResult r = run_process({"/nonexistent/program"}, 10);
  EXPECT_FALSE(r.started);
  EXPECT_EQ(r.spawn_error, ENOENT);
}

TEST(RunProcess, KillsTheProcessGroupOnTimeout) {
  const auto start = std::chrono::steady_clock::now();
  // The grandchild keeps the pipe open; killing only the shell would hang the read.
  const ProcessResult r = run_process({"sh", "-c", "sleep 30 & sleep 30"}, 0.3);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.succeeded());
  EXPECT_LT(elapsed, 20.0);  // killed at 0.3 s, not after the 30 s sleeps (a loaded machine)
}

TEST(FindExecutable, SearchesPathAndChecksExplicitPaths) {
  EXPECT_FALSE(find_executable("sh").empty());
  EXPECT_EQ(find_executable("/nonexistent"), "");
  EXPECT_EQ(find_executable("hisnet-surely-no-such-program"), "");
  EXPECT_EQ(find_executable("/etc/passwd"), "");  // exists, not executable
}

}  // namespace
}  // namespace hisnet::runtime::jit
