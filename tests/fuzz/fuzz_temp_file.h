#pragma once
/// \file
/// A scratch file for the harnesses whose parser reads a path (the --vehicle JSON reader, the
/// runs.jsonl reader): one per process, created with mkstemp in $TMPDIR (or /tmp), rewritten
/// with each input and removed at exit.

#include <cstddef>
#include <cstdint>
#include <string>

namespace hisnet::fuzz {

class FuzzTempFile {
 public:
  /// The process's scratch file, created on first use; `suffix` ends its name (e.g. ".json").
  static FuzzTempFile& instance(const std::string& suffix);
  FuzzTempFile(const FuzzTempFile&) = delete;
  FuzzTempFile& operator=(const FuzzTempFile&) = delete;
  ~FuzzTempFile();

  /// Replaces the file's content with the bytes; aborts when the file cannot be written.
  void write(const std::uint8_t* data, std::size_t size) const;
  const std::string& path() const { return path_; }

 private:
  explicit FuzzTempFile(const std::string& suffix);
  std::string path_;
  int fd_ = -1;
};

}  // namespace hisnet::fuzz
