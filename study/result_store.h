#pragma once
/// \file
/// The result file of a study: one JSON record per line, each with a "format", a "config_hash"
/// and a "checksum" of the rest of the line (FNV-1a 64 over the record's canonical JSON, the
/// config hash included). Reading believes no line it cannot verify: a line that does not parse
/// (torn by an interruption), has no or a wrong checksum (edited, forged, or written by an
/// older hisnet), or fails the caller's shape check (RecordCheck: e.g. "J": null where a number
/// is required) is rejected with its line number and reason, and its job is recomputed. Records
/// of another format are set aside. The first append after opening a file with such lines first
/// rewrites it atomically with only the good records (a compaction), so the bad lines are
/// reported once. Appending writes one whole line and fsyncs it, so an interrupted study loses
/// at most the record being written and resumes from the rest. Thread-safe. Generic: the study
/// decides what a record holds.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hisnet::study {

/// Why a stored record cannot be used ("" when it can): the caller's check of a record's shape
/// and types, run on every line whose checksum holds.
using RecordCheck = std::function<std::string(const nlohmann::json& record)>;

/// A line of the file that is not used, and why.
struct RejectedLine {
  int line = 0;  ///< 1-based
  std::string reason;
};

class ResultStore {
 public:
  /// Opens (creating) path for appending and reads the records already there; `format` is the
  /// records' schema version, `check` (optional) their shape check. Throws OptionError naming
  /// the path when it cannot be opened for writing.
  ResultStore(const std::string& path, std::string format, RecordCheck check = {});
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  const std::string& path() const { return path_; }
  const std::string& format() const { return format_; }
  /// The stored record with this config hash (the last good line with it wins), without its
  /// checksum.
  std::optional<nlohmann::json> find(const std::string& config_hash) const;
  /// Lines read at start that were not used (other than other formats), in file order.
  const std::vector<RejectedLine>& rejected_lines() const { return rejected_; }
  /// rejected_lines().size().
  int skipped_lines() const { return static_cast<int>(rejected_.size()); }
  /// Records of another format: read, never reused.
  int older_format_lines() const { return older_; }
  /// One sentence naming the rejected lines and why (first few), or "" when there are none.
  std::string rejected_note() const;
  /// Appends one record (its "format" must be this store's; throws std::invalid_argument
  /// otherwise, a bug of the caller) and fsyncs; compacts the file first when it holds
  /// rejected or other-format lines. Throws UserError naming the file when the write fails (a
  /// full disk, a folder without write permission).
  void append(const nlohmann::ordered_json& record);

  /// The records of `path` a store of `format` would reuse (verified as the constructor does,
  /// without the checksum), read without opening the file for writing or creating it: for a
  /// dry run, which writes nothing. A missing file has none.
  static std::vector<nlohmann::json> read_verified(const std::string& path,
                                                   const std::string& format,
                                                   const RecordCheck& check = {});

  /// The line append() writes for `record`: its JSON with "checksum" added, and a newline.
  static std::string encode_line(const nlohmann::ordered_json& record);

 private:
  void compact_locked();

  std::string path_;
  std::string format_;
  int fd_ = -1;
  int older_ = 0;
  bool needs_compaction_ = false;
  std::vector<RejectedLine> rejected_;
  std::vector<std::string> good_lines_;  ///< verified lines, in file order (for compaction)
  std::map<std::string, nlohmann::json> stored_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hisnet::study
