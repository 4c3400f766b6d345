#pragma once
/// \file
/// Python keyword arguments as command-line options, so that the Python module reaches every
/// option of a command with the command's own checks and messages: `bump_height=0.05` is
/// `--bump-height 0.05`, `fresh=True` is `--fresh` (False and None: left out), a dict is
/// `NAME=VALUE,...` (values=dict(R=1e8) is `--set R=1e8`), a list or tuple repeats the
/// option (network=['N4', 'N17'] is `--network N4 --network N17`; inside a dict it is joined by
/// commas), an integer (NumPy's too) is written exactly, a float in the shortest form that
/// reads back to the same double, and a path (os.PathLike) is os.fsdecode's text; NumPy bools
/// are bools. A string with a NUL character is refused (C strings would end there).

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace hisnet::python {

/// The text of one option value (see the file comment). Throws hisnet::ValueError naming
/// `option` for a value of another type.
std::string option_text(const pybind11::handle& value, const std::string& option);

/// Appends `--name value` (or `--name` for True) for each keyword of `kwargs` to `args`.
void append_options(const pybind11::dict& kwargs, std::vector<std::string>& args);

/// A Python bool or a numpy.bool_.
bool is_bool(const pybind11::handle& value);

/// `--` + the keyword with '_' turned into '-'.
std::string option_name(const std::string& keyword);

}  // namespace hisnet::python
