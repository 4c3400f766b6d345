#pragma once
/// \file
/// The one error hierarchy of hisnet (every layer's exceptions derive from hisnet::Error; the
/// network layer is the lowest, so the root lives here). Two branches:
///  - UserError: bad input the user can fix — text that does not parse (file, line, column), a
///    value out of range (name, value, allowed range), a wrong or singular network, a bad
///    option. The program prints the message and exits with status 2.
///  - InternalError: a bug in hisnet or a failed solver or compiler (CVODE, the C++ compiler of
///    the JIT, the code generator). The program says "internal error ... please report" and
///    exits with status 3.
/// Messages read "what went wrong; what was expected" and name the file, line and column, the
/// element, node or port, or the parameter with its value and allowed range.

#include <stdexcept>
#include <string>
#include <utility>

namespace hisnet {

/// Root of every error hisnet throws. Not thrown itself: a throw site picks a branch.
class Error : public std::runtime_error {
 protected:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Bad input: a file, a value, a network or an option the user can correct.
class UserError : public Error {
 public:
  explicit UserError(const std::string& what) : Error(what) {}
};

/// A bug in hisnet, or a solver or compiler that failed on valid input.
class InternalError : public Error {
 public:
  explicit InternalError(const std::string& what) : Error(what) {}
};

/// Text that does not parse. `where()` is "file:line:column".
class ParseError : public UserError {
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

/// A value outside its allowed range, or not finite. When built from a name and a detail,
/// what() reads "<name> = <detail>" (e.g. "bump.height = 0.7 is out of range (0, 0.5] (m)")
/// and name()/detail() keep the parts, so that a caller who knows the value under another
/// name (the command-line option that gave it) can say so: named("--bump-height") reads
/// "--bump-height: 0.7 is out of range (0, 0.5] (m)".
class ValueError : public UserError {
 public:
  /// A message that carries its name in the text (name() is empty).
  explicit ValueError(const std::string& what) : UserError(what) {}
  ValueError(std::string name, std::string detail)
      : UserError(name + " = " + detail), name_(std::move(name)), detail_(std::move(detail)) {}

  /// The value's name as the thrower knows it (e.g. "bump.height"); empty for a plain message.
  const std::string& name() const { return name_; }
  /// What is wrong with it, without the name (e.g. "0.7 is out of range (0, 0.5] (m)").
  const std::string& detail() const { return detail_; }
  /// The same error under the name the user gave the value: "<option>: <detail>". A plain
  /// message (no name) is kept as it is.
  ValueError named(const std::string& option) const {
    if (name_.empty()) return *this;
    return ValueError(option, detail_, option + ": " + detail_);
  }

 private:
  ValueError(std::string name, std::string detail, const std::string& what)
      : UserError(what), name_(std::move(name)), detail_(std::move(detail)) {}
  std::string name_;
  std::string detail_;
};

/// A network whose connections are wrong (dangling node, duplicate name, unknown port node).
class TopologyError : public UserError {
 public:
  using UserError::UserError;
};

/// A network, or a port of it, that has no impedance (e.g. no path to the reference).
class SingularNetworkError : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace hisnet

/// Throws hisnet::InternalError when an invariant does not hold ("this is a bug").
#define HISNET_DEMAND(cond)                                                                      \
  do {                                                                                           \
    if (!(cond))                                                                                 \
      throw ::hisnet::InternalError(std::string("internal error (this is a bug in hisnet): ") +  \
                                    #cond + " at " + __FILE__ + ":" + std::to_string(__LINE__)); \
  } while (0)
