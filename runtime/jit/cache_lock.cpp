#include "runtime/jit/cache_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hisnet::runtime::jit {

CacheKeyLock::CacheKeyLock(const std::string& path, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) {
    error = "cannot open the lock file '" + path + "': " + std::strerror(errno);
    return;
  }
  int rc = ::flock(fd, LOCK_EX | LOCK_NB);
  if (rc != 0 && errno == EWOULDBLOCK) {
    waited_ = true;
    do {
      rc = ::flock(fd, LOCK_EX);
    } while (rc != 0 && errno == EINTR);
  }
  if (rc != 0) {
    error = "cannot lock '" + path + "': " + std::strerror(errno);
    ::close(fd);
    return;
  }
  fd_ = fd;
}

CacheKeyLock::~CacheKeyLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace hisnet::runtime::jit
