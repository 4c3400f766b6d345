#include "codegen/file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "codegen/errors.h"
#include "support/safe_file.h"

namespace hisnet::codegen {
namespace {

[[noreturn]] void io_error(const std::string& what, const std::filesystem::path& path, int err) {
  throw CodegenError("codegen::write_if_changed(): " + what + " '" + path.string() +
                     "': " + std::strerror(err));
}

std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

void check_text(std::string_view contents) {
  if (contents.find('\r') != std::string_view::npos) {
    throw std::invalid_argument("codegen::write_if_changed(): contents contain CR characters");
  }
  if (!contents.empty() && contents.back() != '\n') {
    throw std::invalid_argument("codegen::write_if_changed(): contents lack a final newline");
  }
}

// Line `index` (0-based) of `text`, without its newline; "" past the end.
std::string line_at(std::string_view text, int index) {
  std::size_t start = 0;
  for (int i = 0; i < index; ++i) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) return "";
    start = nl + 1;
  }
  if (start >= text.size()) return "";
  const std::size_t nl = text.find('\n', start);
  return std::string(text.substr(start, nl == std::string_view::npos ? nl : nl - start));
}

int first_different_line(std::string_view a, std::string_view b) {
  const std::size_t n = std::min(a.size(), b.size());
  int line = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return line;
    if (a[i] == '\n') ++line;
  }
  return line;
}

}  // namespace

WriteOutcome write_if_changed(const std::filesystem::path& path, std::string_view contents) {
  check_text(contents);
  const std::optional<std::string> existing = read_file(path);
  if (existing && *existing == contents) return WriteOutcome::Unchanged;

  const std::filesystem::path parent =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) io_error("cannot create directory for", path, ec.value());

  // An unpredictable name opened O_CREAT|O_EXCL|O_NOFOLLOW: a planted file or symlink is never
  // written through.
  std::string error;
  const support::TempFile tmp =
      support::create_temp_file(parent, path.filename().string(), 0644, error);
  if (tmp.fd < 0) {
    throw CodegenError("codegen::write_if_changed(): cannot create a temporary file for '" +
                       path.string() + "': " + error);
  }
  const int fd = tmp.fd;
  const std::filesystem::path& temp = tmp.path;
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      io_error("cannot write", temp, err);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    io_error("cannot flush", temp, err);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    io_error("cannot rename temporary file onto", path, err);
  }
  return existing ? WriteOutcome::Updated : WriteOutcome::Created;
}

std::vector<WriteOutcome> write_files(const std::filesystem::path& root,
                                      const std::vector<GeneratedFile>& files) {
  std::vector<WriteOutcome> outcomes;
  outcomes.reserve(files.size());
  for (const GeneratedFile& file : files) {
    outcomes.push_back(write_if_changed(root / file.path, file.contents));
  }
  return outcomes;
}

std::vector<FileCheck> check_files(const std::filesystem::path& root,
                                   const std::vector<GeneratedFile>& files) {
  std::vector<FileCheck> stale;
  for (const GeneratedFile& file : files) {
    const std::optional<std::string> actual = read_file(root / file.path);
    FileCheck check;
    check.path = file.path;
    if (!actual) {
      check.state = FileState::Missing;
    } else if (*actual != file.contents) {
      check.state = FileState::Differs;
      const int line = first_different_line(file.contents, *actual);
      check.first_difference_line = line + 1;
      check.expected_line = line_at(file.contents, line);
      check.actual_line = line_at(*actual, line);
    } else {
      continue;
    }
    stale.push_back(std::move(check));
  }
  return stale;
}

std::string describe(const FileCheck& check) {
  switch (check.state) {
    case FileState::UpToDate:
      return check.path + ": up to date";
    case FileState::Missing:
      return check.path + ": missing";
    case FileState::Differs:
      return check.path + ": differs at line " + std::to_string(check.first_difference_line) +
             ": expected `" + check.expected_line + "`, found `" + check.actual_line + "`";
  }
  return check.path + ": invalid state";
}

}  // namespace hisnet::codegen
