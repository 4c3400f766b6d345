#include "cli/report/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "network/errors.h"

namespace hisnet::cli::report {

namespace fs = std::filesystem;

namespace {

std::string errno_text() { return std::strerror(errno); }

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void write_file_atomically(const fs::path& path, std::string_view content) {
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw UserError("cannot write '" + path.string() + "': " + errno_text());
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      ::unlink(tmp.c_str());
      throw UserError("cannot write '" + path.string() + "': " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = errno_text();
    ::unlink(tmp.c_str());
    throw UserError("cannot write '" + path.string() + "': " + why);
  }
  replace_file(tmp, path);
}

void replace_file(const fs::path& from, const fs::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(from.c_str());
    throw UserError("cannot replace '" + to.string() + "': " + why);
  }
  sync_directory(to.parent_path());
}

void ensure_writable_directory(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw UserError(option + " " + dir.string() + ": exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec)
    throw UserError(option + " " + dir.string() + ": cannot create the folder: " + ec.message());
  const fs::path probe = dir / (".hisnet-write-test." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw UserError(option + " " + dir.string() + ": the folder is not writable: " + errno_text());
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace hisnet::cli::report
