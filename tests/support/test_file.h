#pragma once
/// \file
/// Input files written by a test, in a folder of the test process's own: ctest runs the cases
/// of one binary as parallel processes, so a fixed name in /tmp shared between cases lets one
/// read another's half-written file.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace hisnet::testing {

/// Writes `text` to `<tmp>/hisnet-test-<pid>/<name>` and returns the path.
inline std::string write_test_file(const std::string& name, const std::string& text) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("hisnet-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace hisnet::testing
