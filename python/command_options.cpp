#include "python/command_options.h"

#include <fmt/format.h>

#include "network/errors.h"

namespace py = pybind11;

namespace hisnet::python {

std::string option_name(const std::string& keyword) {
  std::string name = "--" + keyword;
  for (char& ch : name) {
    if (ch == '_') ch = '-';
  }
  return name;
}

bool is_bool(const py::handle& value) {
  if (PyBool_Check(value.ptr())) return true;
  if (PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr()) || PyUnicode_Check(value.ptr()) ||
      PyDict_Check(value.ptr()) || PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    return false;  // the common cases, without the attribute lookups below
  }
  // numpy.bool_ is no Python bool (and no int): recognised by its type's name and module.
  const py::handle type = value.get_type();
  return py::str(type.attr("__name__")).cast<std::string>() == "bool_" &&
         py::str(type.attr("__module__")).cast<std::string>() == "numpy";
}

namespace {

// A string handed to the command line: C strings end at a NUL, which would cut it silently.
std::string checked_text(std::string text, const std::string& option) {
  if (text.find('\0') != std::string::npos) {
    throw ValueError(option + ": the value contains a NUL character");
  }
  return text;
}

}  // namespace

std::string option_text(const py::handle& value, const std::string& option) {
  if (is_bool(value))
    return py::bool_(py::reinterpret_borrow<py::object>(value)) ? "true" : "false";
  // Exact integers, NumPy's included (through __index__, never through a double).
  if (py::isinstance<py::int_>(value) ||
      (!py::isinstance<py::float_>(value) && py::hasattr(value, "__index__"))) {
    PyObject* index = PyNumber_Index(value.ptr());
    if (index == nullptr) throw py::error_already_set();
    return py::str(py::reinterpret_steal<py::object>(index)).cast<std::string>();
  }
  // The shortest text that reads back to the same double.
  if (py::isinstance<py::float_>(value)) return fmt::format("{}", value.cast<double>());
  if (py::isinstance<py::str>(value)) return checked_text(value.cast<std::string>(), option);
  if (py::hasattr(value, "__fspath__")) {
    return checked_text(py::module_::import("os").attr("fsdecode")(value).cast<std::string>(),
                        option);
  }
  if (py::isinstance<py::dict>(value)) {
    std::string text;
    for (const auto& [k, v] : value.cast<py::dict>()) {
      text +=
          (text.empty() ? "" : ",") + py::str(k).cast<std::string>() + "=" + option_text(v, option);
    }
    return text;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text;
    for (const auto& item : value) text += (text.empty() ? "" : ",") + option_text(item, option);
    return text;
  }
  // numpy scalars and other numbers: through float() when they have it.
  if (py::hasattr(value, "__float__")) {
    return fmt::format("{}", py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
  }
  throw ValueError(option + ": a value of type " +
                   py::str(value.get_type().attr("__name__")).cast<std::string>() +
                   " cannot be an option value; give a number, a string, a path, a list or a dict");
}

void append_options(const py::dict& kwargs, std::vector<std::string>& args) {
  for (const auto& [key, value] : kwargs) {
    const std::string name = option_name(py::str(key).cast<std::string>());
    if (value.is_none()) continue;
    if (is_bool(value)) {
      if (py::bool_(py::reinterpret_borrow<py::object>(value))) args.push_back(name);
      continue;
    }
    // A list is the option repeated (--network A --network B); option_text joins a list
    // inside a dict or a single value.
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      for (const auto& item : value) {
        args.push_back(name);
        args.push_back(option_text(item, name));
      }
      continue;
    }
    args.push_back(name);
    args.push_back(option_text(value, name));
  }
}

}  // namespace hisnet::python
