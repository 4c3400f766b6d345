#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace hisnet::codegen {

/// Base class of every error the code generator throws. codegen/ is an offline tool, so it
/// reports problems with exceptions; messages read "where(): what; got <value>".
class CodegenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The expression handed to the lowering contains a node kind the IR cannot represent (a
/// function other than exp/log, a non-integer non-half-integer power, a complex number, a symbol
/// that is not an input, ...). kind() names the offending node kind, e.g. "function tan".
class UnsupportedExpressionError : public CodegenError {
 public:
  UnsupportedExpressionError(std::string kind, const std::string& message)
      : CodegenError(message), kind_(std::move(kind)) {}

  /// The node kind that could not be lowered, e.g. "function tan" or "power with exponent 1/3".
  const std::string& kind() const noexcept { return kind_; }

 private:
  std::string kind_;
};

/// An invariant of the code generator itself was violated: this is a bug in hisnet, not in the
/// caller's input.
class CodegenBug : public std::logic_error {
 public:
  explicit CodegenBug(const std::string& what) : std::logic_error(what + " (this is a bug)") {}
};

}  // namespace hisnet::codegen
