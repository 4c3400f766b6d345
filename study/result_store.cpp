#include "study/result_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "network/errors.h"
#include "runtime/errors.h"
#include "support/safe_file.h"

namespace hisnet::study {

struct ResultStore::Impl {
  std::mutex mutex;
};

namespace {

constexpr const char* kChecksumKey = "checksum";

// FNV-1a 64 over the record's canonical JSON (sorted keys), its checksum field left out.
std::string checksum_of(nlohmann::json record) {
  record.erase(kChecksumKey);
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : record.dump()) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016" PRIx64, h);
  return buf;
}

// Why `j` (a parsed line) is not a usable record of `format` ("" when it is); sets `other`
// when it is a record of another format.
std::string line_problem(const nlohmann::json& j, const std::string& format,
                         const RecordCheck& check, bool& other) {
  other = false;
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string()) {
    return "not a result record";
  }
  if (j["format"].get<std::string>() != format) {
    other = true;
    return "";
  }
  if (!j.contains("config_hash") || !j["config_hash"].is_string()) return "no config_hash";
  if (!j.contains(kChecksumKey)) return "no checksum (written by an older hisnet)";
  if (!j[kChecksumKey].is_string() || j[kChecksumKey].get<std::string>() != checksum_of(j)) {
    return "checksum mismatch (the line was altered)";
  }
  if (check) {
    nlohmann::json bare = j;
    bare.erase(kChecksumKey);
    try {
      return check(bare);
    } catch (const std::exception& e) {
      return std::string("wrong shape: ") + e.what();
    }
  }
  return "";
}

// What a result file holds, as the store reads it.
struct ReadFile {
  std::vector<RejectedLine> rejected;
  std::vector<std::string> good_lines;
  std::map<std::string, nlohmann::json> stored;  // by config hash, without the checksum
  int older = 0;
  bool needs_compaction = false;
};

ReadFile read_result_file(const std::string& path, const std::string& format,
                          const RecordCheck& check) {
  ReadFile r;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const bool torn = in.eof();  // no final newline: an interrupted write
    if (line.empty()) continue;
    nlohmann::json j;
    std::string why;
    bool other = false;
    try {
      j = nlohmann::json::parse(line);
      why = line_problem(j, format, check, other);
    } catch (const std::exception&) {
      why = "not JSON (a line torn by an interruption)";
    }
    if (torn) r.needs_compaction = true;  // rewritten whole before the next append
    if (other) {
      ++r.older;  // another hisnet's records: not reused
      r.needs_compaction = true;
    } else if (!why.empty()) {
      r.rejected.push_back({number, why});
      r.needs_compaction = true;
    } else {
      r.good_lines.push_back(line);
      j.erase(kChecksumKey);
      const std::string hash = j["config_hash"].get<std::string>();
      r.stored[hash] = std::move(j);
    }
  }
  return r;
}

}  // namespace

std::string ResultStore::encode_line(const nlohmann::ordered_json& record) {
  nlohmann::ordered_json line = record;
  line.erase(kChecksumKey);
  line[kChecksumKey] = checksum_of(nlohmann::json::parse(line.dump()));
  return line.dump() + "\n";
}

std::vector<nlohmann::json> ResultStore::read_verified(const std::string& path,
                                                       const std::string& format,
                                                       const RecordCheck& check) {
  std::vector<nlohmann::json> out;
  for (auto& [hash, record] : read_result_file(path, format, check).stored) {
    out.push_back(std::move(record));
  }
  return out;
}

ResultStore::ResultStore(const std::string& path, std::string format, RecordCheck check)
    : path_(path), format_(std::move(format)), impl_(std::make_unique<Impl>()) {
  ReadFile r = read_result_file(path, format_, check);
  rejected_ = std::move(r.rejected);
  good_lines_ = std::move(r.good_lines);
  stored_ = std::move(r.stored);
  older_ = r.older;
  needs_compaction_ = r.needs_compaction;
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw runtime::OptionError("cannot open '" + path + "' for appending: " + std::strerror(errno));
  }
}

ResultStore::~ResultStore() {
  if (fd_ >= 0) ::close(fd_);
}

std::string ResultStore::rejected_note() const {
  if (rejected_.empty()) return "";
  std::string s = std::to_string(rejected_.size()) + " line(s) of " + path_ +
                  " cannot be trusted and are recomputed:";
  const std::size_t shown = std::min<std::size_t>(rejected_.size(), 5);
  for (std::size_t i = 0; i < shown; ++i) {
    s += (i ? "; " : " ") + std::string("line ") + std::to_string(rejected_[i].line) + ": " +
         rejected_[i].reason;
  }
  if (shown < rejected_.size()) s += "; ...";
  return s;
}

std::optional<nlohmann::json> ResultStore::find(const std::string& config_hash) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = stored_.find(config_hash);
  if (it == stored_.end()) return std::nullopt;
  return it->second;
}

// Rewrites the file with the good lines only (atomically) and appends to the new file.
void ResultStore::compact_locked() {
  std::string content;
  for (const std::string& l : good_lines_) content += l + "\n";
  std::string error;
  if (!support::write_file_atomically(path_, content, error)) throw UserError(error);
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw UserError("cannot reopen '" + path_ + "': " + std::strerror(errno));
  ::close(fd_);
  fd_ = fd;
  needs_compaction_ = false;
}

void ResultStore::append(const nlohmann::ordered_json& record) {
  if (!record.contains("format") || record["format"] != format_ ||
      !record.contains("config_hash")) {
    throw std::invalid_argument("result record for '" + path_ + "' needs format '" + format_ +
                                "' and a config_hash");
  }
  const std::string line = encode_line(record);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (needs_compaction_) compact_locked();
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
  good_lines_.push_back(line.substr(0, line.size() - 1));
  nlohmann::json stored = nlohmann::json::parse(line);
  stored.erase(kChecksumKey);
  stored_[record["config_hash"].get<std::string>()] = std::move(stored);
}

}  // namespace hisnet::study
