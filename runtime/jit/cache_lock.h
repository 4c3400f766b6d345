#pragma once
/// \file
/// The per-key lock of the JIT cache: an exclusive flock(2) on <cache>/hisnet-<key>.lock, held
/// while one process (or thread) checks, compiles and installs the library of that key, so that
/// two ranks of an MPI study on one node, or two threads of one process, never compile the same
/// source at once: the second waits, then finds and loads the first one's library. The lock
/// goes with the descriptor, so a process that dies (even by SIGKILL) releases it; the lock file
/// itself stays (an empty file, harmless, reused by the next compile of that key).

#include <string>

namespace hisnet::runtime::jit {

class CacheKeyLock {
 public:
  /// Opens (creating, 0600, O_NOFOLLOW) `path` and waits for the exclusive lock. On failure
  /// (the file cannot be opened or locked) locked() is false and `error` says why.
  CacheKeyLock(const std::string& path, std::string& error);
  ~CacheKeyLock();
  CacheKeyLock(const CacheKeyLock&) = delete;
  CacheKeyLock& operator=(const CacheKeyLock&) = delete;

  bool locked() const noexcept { return fd_ >= 0; }
  /// True when the lock was not free at once: another holder was compiling this key.
  bool waited() const noexcept { return waited_; }

 private:
  int fd_ = -1;
  bool waited_ = false;
};

}  // namespace hisnet::runtime::jit
