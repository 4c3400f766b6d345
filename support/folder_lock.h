#pragma once
/// \file
/// An exclusive lock on an output folder: flock() on `<folder>/.hisnet.lock`, held while the
/// object lives and released by the kernel when the process ends (also on kill -9), so a
/// second study on the same folder is refused at once instead of duplicating the first.

#include <filesystem>
#include <optional>
#include <string>

namespace hisnet::support {

class FolderLock {
 public:
  /// Takes the lock without waiting. std::nullopt with `error` set when another process holds
  /// it ("held by another process") or the lock file cannot be opened.
  static std::optional<FolderLock> try_lock(const std::filesystem::path& folder,
                                            std::string& error);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  /// The lock file, `<folder>/.hisnet.lock`.
  static std::filesystem::path lock_file(const std::filesystem::path& folder);

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace hisnet::support
