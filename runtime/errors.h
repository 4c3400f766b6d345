#pragma once
/// \file
/// Exception types of the runtime layer. All derive from std::invalid_argument: each one reports
/// bad input (a parameter, an option, a model description) with the offending name and value.

#include <stdexcept>

namespace hisnet::runtime {

/// A vehicle/HIS parameter is unknown, non-finite, out of range or inconsistent.
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A load-case, simulation or cost option is invalid.
class OptionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A model description (branch operator, state-space shapes, input history) is invalid.
class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace hisnet::runtime
