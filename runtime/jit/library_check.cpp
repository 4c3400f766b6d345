#include "runtime/jit/library_check.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "runtime/jit/sha256.h"

namespace hisnet::runtime::jit {

std::string hash_path(const LoadInfo& info) { return info.library_path + ".sha256"; }

int verify_library(const LoadInfo& info, std::string& why) {
  const int fd = ::open(info.library_path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    why = std::string("cannot open it: ") + std::strerror(errno);
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid()) {
    why = "it is not a regular file owned by this user";
    ::close(fd);
    return -1;
  }
  Sha256 hash;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      why = std::string("cannot read it: ") + std::strerror(errno);
      ::close(fd);
      return -1;
    }
    if (n == 0) break;
    hash.update(std::string_view(buffer, static_cast<std::size_t>(n)));
  }
  std::optional<std::string> recorded;
  if (std::ifstream in(hash_path(info), std::ios::binary); in) {
    std::ostringstream text;
    text << in.rdbuf();
    recorded = text.str();
  }
  if (recorded) {
    while (!recorded->empty() && std::isspace(static_cast<unsigned char>(recorded->back()))) {
      recorded->pop_back();
    }
  }
  if (!recorded || recorded->empty()) {
    why = "no hash was recorded for it (an older hisnet built it, or a build was interrupted)";
  } else if (hash.hex_digest() != *recorded) {
    why = "its SHA-256 differs from the one recorded when it was built (torn, altered or foreign)";
  } else {
    return fd;
  }
  ::close(fd);
  return -1;
}

}  // namespace hisnet::runtime::jit
