#include "study/result_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "network/errors.h"
#include "runtime/errors.h"

namespace hisnet::study {

struct ResultStore::Impl {
  std::mutex mutex;
};

ResultStore::ResultStore(const std::string& path, std::string format)
    : path_(path), format_(std::move(format)), impl_(std::make_unique<Impl>()) {
  bool needs_newline = false;
  {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(line);
      } catch (const std::exception&) {
        ++skipped_;  // torn by an interruption
        continue;
      }
      if (!j.is_object() || !j.contains("format") || !j["format"].is_string()) {
        ++skipped_;
      } else if (j["format"].get<std::string>() != format_) {
        ++older_;  // another hisnet's records: not reused
      } else if (!j.contains("config_hash") || !j["config_hash"].is_string()) {
        ++skipped_;
      } else {
        const std::string hash = j["config_hash"].get<std::string>();
        stored_[hash] = std::move(j);
      }
    }
    std::ifstream tail(path, std::ios::binary | std::ios::ate);
    if (tail && tail.tellg() > 0) {
      tail.seekg(-1, std::ios::end);
      needs_newline = tail.get() != '\n';
    }
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw runtime::OptionError("cannot open '" + path + "' for appending: " + std::strerror(errno));
  }
  if (needs_newline && ::write(fd_, "\n", 1) != 1) {
    throw runtime::OptionError("cannot write to '" + path + "': " + std::strerror(errno));
  }
}

ResultStore::~ResultStore() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<nlohmann::json> ResultStore::find(const std::string& config_hash) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = stored_.find(config_hash);
  if (it == stored_.end()) return std::nullopt;
  return it->second;
}

void ResultStore::append(const nlohmann::ordered_json& record) {
  if (!record.contains("format") || record["format"] != format_ ||
      !record.contains("config_hash")) {
    throw std::invalid_argument("result record for '" + path_ + "' needs format '" + format_ +
                                "' and a config_hash");
  }
  const std::string line = record.dump() + "\n";
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const char* p = line.data();
  std::size_t left = line.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw UserError("cannot append to '" + path_ + "': " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) {
    throw UserError("cannot fsync '" + path_ + "': " + std::strerror(errno));
  }
  stored_[record["config_hash"].get<std::string>()] = nlohmann::json(record);
}

}  // namespace hisnet::study
