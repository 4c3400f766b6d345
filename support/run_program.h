#pragma once
/// \file
/// Runs a program directly (fork + execv, no shell: nothing in the arguments is interpreted)
/// and waits for it.

#include <string>
#include <vector>

namespace hisnet::support {

/// Runs argv[0] (a path) with argv[1..], stdout and stderr to `log_fd` when >= 0 (else
/// inherited), stdin from /dev/null. Returns its exit status, or -1 when it could not be
/// started or was killed by a signal.
int run_program(const std::vector<std::string>& argv, int log_fd = -1);

}  // namespace hisnet::support
