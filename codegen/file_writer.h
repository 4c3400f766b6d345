#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "codegen/generated_file.h"

namespace hisnet::codegen {

/// What write_if_changed() did.
enum class WriteOutcome { Unchanged, Created, Updated };

/// Writes `contents` to `path` unless the file already holds exactly these bytes (then its
/// mtime is left alone, so builds depending on it do not rerun). The new file is written to a
/// temporary file in the same directory (an unpredictable name opened O_CREAT|O_EXCL|O_NOFOLLOW,
/// support/safe_file.h, so a planted symlink is never written through) and renamed over `path`,
/// so readers never see a partial file. Parent directories are created. Throws
/// std::invalid_argument if `contents` is not normalised text (contains CR, or is non-empty without
/// a final LF) and CodegenError on I/O failure.
WriteOutcome write_if_changed(const std::filesystem::path& path, std::string_view contents);

/// Writes every file below `root` with write_if_changed(); returns the outcomes in order.
std::vector<WriteOutcome> write_files(const std::filesystem::path& root,
                                      const std::vector<GeneratedFile>& files);

/// State of one file in check mode.
enum class FileState { UpToDate, Missing, Differs };

/// Result of comparing one expected file with what is on disk.
struct FileCheck {
  std::string path;  ///< as given in GeneratedFile::path
  FileState state = FileState::UpToDate;
  int first_difference_line = 0;  ///< 1-based; 0 unless state == Differs
  std::string expected_line;      ///< the generator's line there ("" past the end)
  std::string actual_line;        ///< the file's line there ("" past the end)
};

/// Check mode: compares every file below `root` with the generator output without writing
/// anything. Returns one entry per stale file (missing or different), in input order; an empty
/// result means everything is up to date.
std::vector<FileCheck> check_files(const std::filesystem::path& root,
                                   const std::vector<GeneratedFile>& files);

/// One-line human-readable description of a stale file, e.g.
/// "generated/half_car.cpp: differs at line 12: expected `...`, found `...`".
std::string describe(const FileCheck& check);

}  // namespace hisnet::codegen
