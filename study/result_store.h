#pragma once
/// \file
/// The result file of a study: one JSON record per line, each with a "format" and a
/// "config_hash". Reading skips lines that do not parse (a line torn by an interruption) and
/// sets aside records of another format (an older hisnet); appending writes one whole line and
/// fsyncs it, so an interrupted study loses at most the record being written and resumes from
/// the rest. Thread-safe. Generic: the study decides what a record holds.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace hisnet::study {

class ResultStore {
 public:
  /// Opens (creating) path for appending and reads the records already there; `format` is the
  /// records' schema version. Throws OptionError naming the path when it cannot be opened for
  /// writing.
  ResultStore(const std::string& path, std::string format);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  const std::string& path() const { return path_; }
  const std::string& format() const { return format_; }
  /// The stored record with this config hash (the last line with it wins).
  std::optional<nlohmann::json> find(const std::string& config_hash) const;
  /// Lines read at start that did not parse, or were not records (no config_hash).
  int skipped_lines() const { return skipped_; }
  /// Records of another format: read, never reused.
  int older_format_lines() const { return older_; }
  /// Appends one record (its "format" must be this store's; throws std::invalid_argument
  /// otherwise, a bug of the caller) and fsyncs. Throws UserError naming the file when the
  /// write fails (a full disk, a folder without write permission).
  void append(const nlohmann::ordered_json& record);

 private:
  std::string path_;
  std::string format_;
  int fd_ = -1;
  int skipped_ = 0;
  int older_ = 0;
  std::map<std::string, nlohmann::json> stored_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hisnet::study
