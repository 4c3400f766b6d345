#pragma once

#include <string>
#include <vector>

namespace hisnet::runtime::jit {

/// What happened to a child process started by run_process().
struct ProcessResult {
  bool started = false;  ///< false: posix_spawn failed, see spawn_error
  int spawn_error = 0;   ///< errno of the failed spawn (ENOENT, EACCES, ...)
  bool exited = false;   ///< exited normally; see exit_code
  int exit_code = -1;
  int signal = 0;          ///< terminating signal, 0 if none
  bool timed_out = false;  ///< killed after the timeout
  std::string output;      ///< stdout and stderr, interleaved, truncated at max_output bytes

  bool succeeded() const noexcept { return started && exited && exit_code == 0 && !timed_out; }
};

/// Runs argv[0] with arguments argv[1..] directly (posix_spawn, no shell, so nothing in argv is
/// interpreted), stdin from /dev/null, stdout and stderr captured. argv[0] is looked up in PATH
/// when it has no '/'. The child gets its own process group; on timeout the whole group is
/// killed with SIGKILL. Never throws.
ProcessResult run_process(const std::vector<std::string>& argv, double timeout_seconds,
                          std::size_t max_output = 1 << 20) noexcept;

/// Finds an executable: `name` itself if it contains '/', else the first match in $PATH. Returns
/// the path, or "" if there is no executable regular file of that name.
std::string find_executable(const std::string& name);

}  // namespace hisnet::runtime::jit
