#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace hisnet::runtime::jit {

/// Outcome of a JIT operation. Every failure carries a message meant for the user.
enum class Status {
  Ok,
  CompilerNotFound,  ///< no compiler at the configured path, or `--version` failed
  CompileFailed,     ///< the compiler exited non-zero (message: first lines of its output)
  CompileTimedOut,   ///< the compiler exceeded JitOptions::timeout_seconds and was killed
  LoadFailed,        ///< dlopen() failed
  SymbolNotFound,    ///< dlsym() found no such symbol
  AbiMismatch,       ///< <prefix>abi_version() missing or not kGeneratedAbiVersion
  SpecHashMismatch,  ///< <prefix>spec_hash() differs from JitOptions::expected_spec_hash
  IoError,           ///< the cache directory or a cache file could not be written
  InternalError,     ///< an unexpected exception inside the JIT (a bug)
};

/// Stable name of a status ("ok", "compiler_not_found", ...).
std::string_view status_name(Status status) noexcept;

/// A value or a failure status with a message, like Eigen's info(): check ok() before value().
template <class T>
class Result {
 public:
  static Result success(T value) { return Result(Status::Ok, {}, std::move(value)); }
  static Result failure(Status status, std::string message) {
    return Result(status, std::move(message), std::nullopt);
  }

  bool ok() const noexcept { return status_ == Status::Ok; }
  explicit operator bool() const noexcept { return ok(); }
  Status status() const noexcept { return status_; }
  const std::string& message() const noexcept { return message_; }

  /// The value; calling it on a failure is a programming error and throws std::logic_error.
  const T& value() const& {
    require_value();
    return *value_;
  }
  T& value() & {
    require_value();
    return *value_;
  }
  T&& value() && {
    require_value();
    return std::move(*value_);
  }

 private:
  Result(Status status, std::string message, std::optional<T> value)
      : status_(status), message_(std::move(message)), value_(std::move(value)) {}

  void require_value() const {
    if (!value_) {
      throw std::logic_error("jit::Result::value() called on a failure (" +
                             std::string(status_name(status_)) + "): " + message_);
    }
  }

  Status status_;
  std::string message_;
  std::optional<T> value_;
};

}  // namespace hisnet::runtime::jit
