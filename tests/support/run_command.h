#pragma once
/// \file
/// Runs the hisnet binary in a test and captures its output and exit status.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hisnet::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

inline CommandResult run_hisnet(const std::string& args) {
  const std::string cmd = std::string(HISNET_BINARY) + " " + args + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace hisnet::testing
