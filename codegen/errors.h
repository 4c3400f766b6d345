#pragma once

#include <string>
#include <utility>

#include "network/errors.h"

namespace hisnet::codegen {

/// Base class of the code generator's own failures: the generator could not lower or emit what
/// the symbolic layer derived (an internal error: the input was a valid network). Messages read
/// "where(): what; got <value>". Bad input to the generator (a spec file, a netlist) throws the
/// user errors of network/errors.h instead.
class CodegenError : public InternalError {
 public:
  using InternalError::InternalError;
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
class CodegenBug : public InternalError {
 public:
  explicit CodegenBug(const std::string& what) : InternalError(what + " (this is a bug)") {}
};

}  // namespace hisnet::codegen
