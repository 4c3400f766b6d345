#include "support/safe_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hisnet::support {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("hisnet-safe-file-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SafeFile, AtomicWriteReplacesAPlantedSymlinkInsteadOfWritingThroughIt) {
  const fs::path dir = fresh_dir("symlink");
  std::ofstream(dir / "victim") << "precious\n";
  fs::create_symlink(dir / "victim", dir / "report.json");
  std::string error;
  ASSERT_TRUE(write_file_atomically(dir / "report.json", "new\n", error)) << error;
  EXPECT_EQ(slurp(dir / "victim"), "precious\n");
  EXPECT_FALSE(fs::is_symlink(dir / "report.json"));
  EXPECT_EQ(slurp(dir / "report.json"), "new\n");
}

TEST(SafeFile, TemporaryNamesAreUnpredictableAndNeverReused) {
  const fs::path dir = fresh_dir("names");
  std::string error;
  const TempFile a = create_temp_file(dir, "x", 0600, error);
  const TempFile b = create_temp_file(dir, "x", 0600, error);
  ASSERT_GE(a.fd, 0) << error;
  ASSERT_GE(b.fd, 0) << error;
  EXPECT_NE(a.path, b.path);
  // ".x." and 12 random characters: no pid, nothing a second user could guess.
  EXPECT_EQ(a.path.filename().string().size(), 3u + 12u);
  EXPECT_EQ(a.path.filename().string().find(std::to_string(::getpid())), std::string::npos);
  ::close(a.fd);
  ::close(b.fd);
}

TEST(SafeFile, AtomicWriteLeavesNoTemporaryFileBehind) {
  const fs::path dir = fresh_dir("leftover");
  std::string error;
  ASSERT_TRUE(write_file_atomically(dir / "a.txt", "a\n", error)) << error;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(SafeFile, AWriteIntoAMissingFolderFailsWithAMessageNamingThePath) {
  std::string error;
  EXPECT_FALSE(write_file_atomically("/proc/hisnet-nope/x.json", "x\n", error));
  EXPECT_NE(error.find("/proc/hisnet-nope/x.json"), std::string::npos) << error;
}

TEST(SafeFile, PrivateDirectoriesAreCreated0700) {
  const fs::path dir = fresh_dir("private") / "cache";
  std::string error;
  ASSERT_TRUE(ensure_private_directory(dir, error)) << error;
  struct stat st {};
  ASSERT_EQ(::stat(dir.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
  const fs::path work = create_private_directory(dir, "w", error);
  ASSERT_FALSE(work.empty()) << error;
  ASSERT_EQ(::stat(work.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
}

TEST(SafeFile, AWorldWritableFolderIsRefused) {
  const fs::path dir = fresh_dir("world") / "cache";
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0777);
  std::string error;
  EXPECT_FALSE(ensure_private_directory(dir, error));
  EXPECT_NE(error.find("writable by other users"), std::string::npos) << error;
}

TEST(SafeFile, AFolderOwnedBySomeoneElseIsRefused) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to give a folder to another user";
  const fs::path dir = fresh_dir("owner") / "cache";
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0700);
  ASSERT_EQ(::chown(dir.c_str(), 65534, 65534), 0);
  std::string error;
  EXPECT_FALSE(ensure_private_directory(dir, error));
  EXPECT_NE(error.find("owned by user 65534"), std::string::npos) << error;
}

TEST(SafeFile, ControlCharactersAreFoundAndReplaced) {
  EXPECT_EQ(find_control_character("plain/path name"), std::string::npos);
  EXPECT_EQ(find_control_character("a\n!id"), 1u);
  EXPECT_EQ(find_control_character(std::string("a\x7f")), 1u);
  EXPECT_EQ(without_control_characters("a\n!id\r#\t"), "a !id # ");
}

}  // namespace
}  // namespace hisnet::support
