#include "support/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hisnet::support {

std::filesystem::path FolderLock::lock_file(const std::filesystem::path& folder) {
  return folder / ".hisnet.lock";
}

std::optional<FolderLock> FolderLock::try_lock(const std::filesystem::path& folder,
                                               std::string& error) {
  const std::filesystem::path path = lock_file(folder);
  // O_NOFOLLOW: a planted symlink is not followed (and nothing is ever written to the file).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = "cannot open the lock file '" + path.string() + "': " + std::strerror(errno);
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = "the lock file '" + path.string() + "' is not a regular file";
    ::close(fd);
    return std::nullopt;
  }
  while (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    error = errno == EWOULDBLOCK
                ? "another hisnet run is using this folder (it holds the lock '" + path.string() +
                      "'); wait for it to finish or choose another folder"
                : "cannot lock '" + path.string() + "': " + std::strerror(errno);
    ::close(fd);
    return std::nullopt;
  }
  return FolderLock(fd);
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace hisnet::support
