#pragma once
/// \file
/// hisnet's errors as Python exceptions. The hierarchy follows network/errors.h and
/// runtime/errors.h, and each class also derives from the Python built-in a Python user would
/// catch: bad input is a ValueError, an internal error a RuntimeError.
///
///   hisnet.Error(Exception)
///   ├── hisnet.UserError(Error, ValueError)        exit status 2 of the program
///   │   ├── ParseError, TopologyError, SingularNetworkError, ModelError
///   │   └── ValueError ── ParameterError, OptionError
///   └── hisnet.InternalError(Error, RuntimeError)  exit status 3

#include <pybind11/pybind11.h>

namespace hisnet::python {

/// Creates the classes in `m` and registers the translator of every C++ hisnet error (and of
/// CLI11's command-line errors, as UserError).
void register_errors(pybind11::module_& m);

}  // namespace hisnet::python
