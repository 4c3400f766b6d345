#include "tests/fuzz/fuzz_temp_file.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace hisnet::fuzz {

FuzzTempFile& FuzzTempFile::instance(const std::string& suffix) {
  static FuzzTempFile file(suffix);
  return file;
}

FuzzTempFile::FuzzTempFile(const std::string& suffix) {
  const char* dir = std::getenv("TMPDIR");
  std::string pattern = std::string(dir && *dir ? dir : "/tmp") + "/hisnet-fuzz-XXXXXX" + suffix;
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  fd_ = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd_ < 0) {
    std::perror("fuzz: mkstemps");
    std::abort();
  }
  path_ = name.data();
}

FuzzTempFile::~FuzzTempFile() {
  if (fd_ >= 0) ::close(fd_);
  ::unlink(path_.c_str());
}

void FuzzTempFile::write(const std::uint8_t* data, std::size_t size) const {
  if (::ftruncate(fd_, 0) != 0) {
    std::perror("fuzz: ftruncate");
    std::abort();
  }
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
    if (n <= 0) {
      std::perror("fuzz: pwrite");
      std::abort();
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace hisnet::fuzz
