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

std::string option_text(const py::handle& value, const std::string& option) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return fmt::format("{:.17g}", value.cast<double>());
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__fspath__"))
    return py::str(value.attr("__fspath__")()).cast<std::string>();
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
    return fmt::format("{:.17g}",
                       py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
  }
  throw ValueError(option + ": a value of type " +
                   py::str(value.get_type().attr("__name__")).cast<std::string>() +
                   " cannot be an option value; give a number, a string, a path, a list or a dict");
}

void append_options(const py::dict& kwargs, std::vector<std::string>& args) {
  for (const auto& [key, value] : kwargs) {
    const std::string name = option_name(py::str(key).cast<std::string>());
    if (value.is_none()) continue;
    if (py::isinstance<py::bool_>(value)) {
      if (value.cast<bool>()) args.push_back(name);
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
