#pragma once
/// \file
/// Result files are written atomically: to a temporary file with an unpredictable name in the
/// same folder (support/safe_file.h: O_CREAT|O_EXCL|O_NOFOLLOW, so a planted file or symlink is
/// never written through), fsync'd, then renamed over the target (readers see the old file or
/// the new one, never half of one).

#include <filesystem>
#include <string>
#include <string_view>

namespace hisnet::cli::report {

/// Writes `content` to `path` atomically. Throws hisnet::UserError naming the path and the reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Renames `from` over `to` (same folder), fsyncing the folder. Throws hisnet::UserError.
void replace_file(const std::filesystem::path& from, const std::filesystem::path& to);

/// Creates `dir` (and parents) and checks that a file can be created in it, before any long
/// work. Throws hisnet::UserError "<option> DIR: cannot ..." naming the option and the reason.
/// The probe is a support::create_temp_file() (unpredictable name, O_EXCL|O_NOFOLLOW).
void ensure_writable_directory(const std::filesystem::path& dir, const std::string& option);

}  // namespace hisnet::cli::report
