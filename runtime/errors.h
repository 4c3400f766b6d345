#pragma once
/// \file
/// Exception types of the runtime layer, on the user-error branch of the one hierarchy
/// (network/errors.h): each reports bad input (a parameter, an option, a model description)
/// with the offending name and value. Range checks (runtime/numerics/validation.h) build them from
/// a name and a detail, so a caller can re-name the value (ValueError::named).

#include "network/errors.h"

namespace hisnet::runtime {

/// A vehicle/HIS parameter is unknown, non-finite, out of range or inconsistent.
class ParameterError : public ValueError {
 public:
  using ValueError::ValueError;
};

/// A load-case, simulation or cost option is invalid.
class OptionError : public ValueError {
 public:
  using ValueError::ValueError;
};

/// A model description (branch operator, state-space shapes, input history) is invalid: the
/// model the input describes (a network, its values, the vehicle) cannot be built or run.
class ModelError : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace hisnet::runtime
