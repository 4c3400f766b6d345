#include "codegen/file_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "codegen/errors.h"

namespace hisnet::codegen {
namespace {

namespace fs = std::filesystem;

class FileWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(::testing::TempDir()) /
            ("hisnet-file-writer-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path root_;
};

TEST_F(FileWriterTest, CreatesMissingFilesAndDirectories) {
  const fs::path p = root_ / "a" / "b" / "out.cpp";
  EXPECT_EQ(write_if_changed(p, "x\n"), WriteOutcome::Created);
  EXPECT_EQ(read(p), "x\n");
}

TEST_F(FileWriterTest, LeavesIdenticalFilesUntouched) {
  const fs::path p = root_ / "out.cpp";
  write_if_changed(p, "same\n");
  const auto before = fs::last_write_time(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(write_if_changed(p, "same\n"), WriteOutcome::Unchanged);
  EXPECT_EQ(fs::last_write_time(p), before);
}

TEST_F(FileWriterTest, ReplacesChangedFilesAndLeavesNoTemporaries) {
  const fs::path p = root_ / "out.cpp";
  write_if_changed(p, "old\n");
  EXPECT_EQ(write_if_changed(p, "new\n"), WriteOutcome::Updated);
  EXPECT_EQ(read(p), "new\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(root_)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "out.cpp");
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(FileWriterTest, APlantedSymlinkAtTheTargetIsReplacedNotWrittenThrough) {
  write_if_changed(root_ / "victim", "precious\n");
  fs::create_symlink(root_ / "victim", root_ / "out.cpp");
  EXPECT_EQ(write_if_changed(root_ / "out.cpp", "new\n"), WriteOutcome::Updated);
  EXPECT_EQ(read(root_ / "victim"), "precious\n");
  EXPECT_FALSE(fs::is_symlink(root_ / "out.cpp"));
  EXPECT_EQ(read(root_ / "out.cpp"), "new\n");
}

TEST_F(FileWriterTest, RejectsTextThatIsNotNormalised) {
  EXPECT_THROW(write_if_changed(root_ / "crlf.cpp", "a\r\n"), std::invalid_argument);
  EXPECT_THROW(write_if_changed(root_ / "nonl.cpp", "a"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(root_ / "crlf.cpp"));
}

TEST_F(FileWriterTest, ReportsUnwritableTargets) {
  write_if_changed(root_ / "file", "x\n");
  // A regular file where a directory is needed.
  EXPECT_THROW(write_if_changed(root_ / "file" / "child.cpp", "x\n"), CodegenError);
}

TEST_F(FileWriterTest, CheckModeReportsMissingAndDifferingFilesOnly) {
  write_if_changed(root_ / "generated/same.cpp", "one\ntwo\n");
  write_if_changed(root_ / "generated/changed.cpp", "one\ntwo\nthree\n");
  const std::vector<GeneratedFile> expected = {
      {"generated/same.cpp", "one\ntwo\n"},
      {"generated/changed.cpp", "one\nTWO\nthree\n"},
      {"generated/missing.cpp", "x\n"},
  };
  const std::vector<FileCheck> stale = check_files(root_, expected);
  ASSERT_EQ(stale.size(), 2u);
  EXPECT_EQ(stale[0].path, "generated/changed.cpp");
  EXPECT_EQ(stale[0].state, FileState::Differs);
  EXPECT_EQ(stale[0].first_difference_line, 2);
  EXPECT_EQ(describe(stale[0]),
            "generated/changed.cpp: differs at line 2: expected `TWO`, found `two`");
  EXPECT_EQ(stale[1].state, FileState::Missing);
  EXPECT_EQ(describe(stale[1]), "generated/missing.cpp: missing");
  // Check mode writes nothing.
  EXPECT_FALSE(fs::exists(root_ / "generated/missing.cpp"));
}

TEST_F(FileWriterTest, CheckModeFindsTruncatedFiles) {
  write_if_changed(root_ / "t.cpp", "one\n");
  const auto stale = check_files(root_, {{"t.cpp", "one\ntwo\n"}});
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].first_difference_line, 2);
  EXPECT_EQ(stale[0].expected_line, "two");
  EXPECT_EQ(stale[0].actual_line, "");
}

TEST_F(FileWriterTest, WriteFilesThenCheckIsClean) {
  const std::vector<GeneratedFile> files = {{"g/a.h", "a\n"}, {"g/a.cpp", "b\n"}};
  EXPECT_EQ(write_files(root_, files),
            (std::vector<WriteOutcome>{WriteOutcome::Created, WriteOutcome::Created}));
  EXPECT_TRUE(check_files(root_, files).empty());
  EXPECT_EQ(write_files(root_, files),
            (std::vector<WriteOutcome>{WriteOutcome::Unchanged, WriteOutcome::Unchanged}));
}

}  // namespace
}  // namespace hisnet::codegen
