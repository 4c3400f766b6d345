#pragma once
/// \file
/// The error hierarchy of hisnet's offline layers (network/, enumeration/, symbolic/, codegen/).
/// Messages read "what went wrong; what was expected" and name the file, line and column, the
/// element, node or port, or the parameter with its value and allowed range.

#include <stdexcept>
#include <string>

namespace hisnet {

/// Base of every error hisnet reports to a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Text that does not parse. `where()` is "file:line:column".
class ParseError : public Error {
 public:
  ParseError(std::string source, int line, int column, const std::string& what);
  const std::string& source() const { return source_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::string source_;
  int line_;
  int column_;
};

/// A value outside its allowed range, or not finite.
class ValueError : public Error {
 public:
  using Error::Error;
};

/// A network whose connections are wrong (dangling node, duplicate name, unknown port node).
class TopologyError : public Error {
 public:
  using Error::Error;
};

/// A network, or a port of it, that has no impedance (e.g. no path to the reference).
class SingularNetworkError : public Error {
 public:
  using Error::Error;
};

/// An internal invariant failed: this is a bug in hisnet, not in the input.
class InternalError : public Error {
 public:
  using Error::Error;
};

}  // namespace hisnet

/// Throws hisnet::InternalError when an invariant does not hold ("this is a bug").
#define HISNET_DEMAND(cond)                                                                      \
  do {                                                                                           \
    if (!(cond))                                                                                 \
      throw ::hisnet::InternalError(std::string("internal error (this is a bug in hisnet): ") +  \
                                    #cond + " at " + __FILE__ + ":" + std::to_string(__LINE__)); \
  } while (0)
