#include "support/folder_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

namespace hisnet::support {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("hisnet-folder-lock-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(FolderLock, ASecondLockOnTheSameFolderIsRefusedAtOnce) {
  const fs::path dir = fresh_dir("twice");
  std::string error;
  auto first = FolderLock::try_lock(dir, error);
  ASSERT_TRUE(first) << error;
  auto second = FolderLock::try_lock(dir, error);
  EXPECT_FALSE(second);
  EXPECT_NE(error.find("another hisnet run is using this folder"), std::string::npos) << error;
}

TEST(FolderLock, AnotherProcessIsRefusedWhileTheLockIsHeldAndAdmittedAfter) {
  const fs::path dir = fresh_dir("process");
  std::string error;
  auto held = FolderLock::try_lock(dir, error);
  ASSERT_TRUE(held) << error;
  auto child_can_lock = [&] {
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::string e;
      ::_exit(FolderLock::try_lock(dir, e) ? 0 : 1);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  };
  EXPECT_FALSE(child_can_lock());
  held.reset();
  EXPECT_TRUE(child_can_lock());
}

TEST(FolderLock, APlantedSymlinkAsTheLockFileIsNotFollowed) {
  const fs::path dir = fresh_dir("symlink");
  fs::create_symlink("/etc/passwd", FolderLock::lock_file(dir));
  std::string error;
  EXPECT_FALSE(FolderLock::try_lock(dir, error));
  EXPECT_NE(error.find(".hisnet.lock"), std::string::npos) << error;
}

}  // namespace
}  // namespace hisnet::support
