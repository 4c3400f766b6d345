#pragma once
/// \file
/// Files written without trusting the folder they go to (docs/DESIGN.md, "Files and faults").
/// A temporary file gets an unpredictable name (mkstemp-style, 12 random characters) in the
/// target's own folder and is opened O_CREAT|O_EXCL|O_NOFOLLOW, so a file or symlink planted
/// under a guessed name is never followed, truncated or overwritten; the finished file is
/// renamed over the target (rename replaces a symlink at the target, it never writes through
/// it). Failures come back as a message, never as an exception or a crash.

#include <filesystem>
#include <string>
#include <string_view>

namespace hisnet::support {

/// An open, freshly created temporary file.
struct TempFile {
  int fd = -1;
  std::filesystem::path path;
};

/// Creates `<dir>/.<stem>.<12 random characters>` with O_CREAT|O_EXCL|O_NOFOLLOW|O_CLOEXEC and
/// `mode`, retrying on a name that exists. Returns fd -1 and sets `error` on failure.
TempFile create_temp_file(const std::filesystem::path& dir, const std::string& stem, unsigned mode,
                          std::string& error);

/// Writes `content` to `path` atomically: a temporary file from create_temp_file() in the same
/// folder, written whole, fsync'd (when `sync`), renamed over `path`, the folder fsync'd.
/// Returns false and sets `error` (naming `path` and the reason) on failure.
bool write_file_atomically(const std::filesystem::path& path, std::string_view content,
                           std::string& error, unsigned mode = 0644, bool sync = true);

/// Renames `from` over `to` and fsyncs the folder of `to`; on failure removes `from`.
bool replace_file(const std::filesystem::path& from, const std::filesystem::path& to,
                  std::string& error);

/// Creates a private folder (0700) `<dir>/.<stem>.<random>`; returns "" and sets `error` on
/// failure.
std::filesystem::path create_private_directory(const std::filesystem::path& dir,
                                               const std::string& stem, std::string& error);

/// Checks that `dir` (or the folder a symlink there leads to) is owned by this user and writable
/// by nobody else (no group or world write bit). Returns "" when it is, else why not.
std::string private_directory_problem(const std::filesystem::path& dir);

/// Creates `dir` as a private folder (parents as needed with the default mode, the last
/// component 0700) and checks it with private_directory_problem(). Returns false and sets
/// `error` when it cannot be created or is not private.
bool ensure_private_directory(const std::filesystem::path& dir, std::string& error);

/// The first control character (below 0x20, or 0x7f) of `text`, as its position, or npos.
std::size_t find_control_character(std::string_view text);

/// `text` with every control character replaced by a space (for labels in generated scripts).
std::string without_control_characters(std::string_view text);

}  // namespace hisnet::support
