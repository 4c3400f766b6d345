#include "cli/report/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "network/errors.h"
#include "support/safe_file.h"

namespace hisnet::cli::report {

namespace fs = std::filesystem;

void write_file_atomically(const fs::path& path, std::string_view content) {
  std::string error;
  if (!support::write_file_atomically(path, content, error)) throw UserError(error);
}

void replace_file(const fs::path& from, const fs::path& to) {
  std::string error;
  if (!support::replace_file(from, to, error)) throw UserError(error);
}

void ensure_writable_directory(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw UserError(option + " " + dir.string() + ": exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec)
    throw UserError(option + " " + dir.string() + ": cannot create the folder: " + ec.message());
  std::string error;
  const support::TempFile probe = support::create_temp_file(dir, "hisnet-write-test", 0600, error);
  if (probe.fd < 0) {
    throw UserError(option + " " + dir.string() + ": the folder is not writable: " + error);
  }
  ::close(probe.fd);
  ::unlink(probe.path.c_str());
}

}  // namespace hisnet::cli::report
