#include "support/safe_file.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace hisnet::support {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::strerror(err); }

// 12 characters from [0-9A-Za-z] drawn from getrandom() (72 bits: not guessable).
std::string random_name_part() {
  static constexpr char kAlphabet[] =
      "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz";
  std::array<unsigned char, 12> bytes{};
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::getrandom(bytes.data() + got, bytes.size() - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  std::string out;
  for (unsigned char b : bytes) out += kAlphabet[b % 62];
  return out;
}

fs::path folder_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

bool write_all(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

TempFile create_temp_file(const fs::path& dir, const std::string& stem, unsigned mode,
                          std::string& error) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path p = dir / ("." + stem + "." + random_name_part());
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
    if (fd >= 0) return {fd, p};
    if (errno != EEXIST) {
      error = "cannot create a temporary file in '" + dir.string() + "': " + errno_text(errno);
      return {};
    }
  }
  error = "cannot create a temporary file in '" + dir.string() + "': every name was taken";
  return {};
}

bool write_file_atomically(const fs::path& path, std::string_view content, std::string& error,
                           unsigned mode, bool sync) {
  TempFile tmp = create_temp_file(folder_of(path), path.filename().string(), mode, error);
  if (tmp.fd < 0) {
    error = "cannot write '" + path.string() + "': " + error;
    return false;
  }
  if (!write_all(tmp.fd, content) || (sync && ::fsync(tmp.fd) != 0)) {
    error = "cannot write '" + path.string() + "': " + errno_text(errno);
    ::close(tmp.fd);
    ::unlink(tmp.path.c_str());
    return false;
  }
  if (::close(tmp.fd) != 0) {
    error = "cannot write '" + path.string() + "': " + errno_text(errno);
    ::unlink(tmp.path.c_str());
    return false;
  }
  return replace_file(tmp.path, path, error);
}

bool replace_file(const fs::path& from, const fs::path& to, std::string& error) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    error = "cannot replace '" + to.string() + "': " + errno_text(errno);
    ::unlink(from.c_str());
    return false;
  }
  sync_directory(folder_of(to));
  return true;
}

fs::path create_private_directory(const fs::path& dir, const std::string& stem,
                                  std::string& error) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path p = dir / ("." + stem + "." + random_name_part());
    if (::mkdir(p.c_str(), 0700) == 0) return p;
    if (errno != EEXIST) {
      error = "cannot create a private folder in '" + dir.string() + "': " + errno_text(errno);
      return {};
    }
  }
  error = "cannot create a private folder in '" + dir.string() + "': every name was taken";
  return {};
}

std::string private_directory_problem(const fs::path& dir) {
  // stat, not lstat: what matters is who can write into the folder a symlink leads to.
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) return "cannot inspect it: " + errno_text(errno);
  if (!S_ISDIR(st.st_mode)) return "it is not a folder";
  if (st.st_uid != ::geteuid()) {
    return "it is owned by user " + std::to_string(st.st_uid) + ", not by this user (" +
           std::to_string(::geteuid()) + ")";
  }
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0) return "it is writable by other users";
  return "";
}

bool ensure_private_directory(const fs::path& dir, std::string& error) {
  std::error_code ec;
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) {
    error = "cannot create '" + dir.string() + "': " + errno_text(errno);
    return false;
  }
  if (const std::string why = private_directory_problem(dir); !why.empty()) {
    error = "refusing '" + dir.string() + "': " + why +
            " (remove it, or choose another folder, so that no other user can place files there)";
    return false;
  }
  return true;
}

std::size_t find_control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) return i;
  }
  return std::string_view::npos;
}

std::string without_control_characters(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = ' ';
  }
  return out;
}

}  // namespace hisnet::support
