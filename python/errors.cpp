#include "python/errors.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "network/errors.h"
#include "runtime/errors.h"

namespace py = pybind11;

namespace hisnet::python {

namespace {

// The classes live as long as the interpreter; handles are never released (an exception class
// freed before a late translation would be a use after free).
struct Classes {
  PyObject* error = nullptr;
  PyObject* user = nullptr;
  PyObject* internal = nullptr;
  PyObject* parse = nullptr;
  PyObject* value = nullptr;
  PyObject* parameter = nullptr;
  PyObject* option = nullptr;
  PyObject* topology = nullptr;
  PyObject* singular = nullptr;
  PyObject* model = nullptr;
};
Classes g_classes;

PyObject* make_class(py::module_& m, const char* name, std::initializer_list<PyObject*> bases,
                     const char* doc) {
  py::tuple base_tuple(bases.size());
  std::size_t i = 0;
  for (PyObject* b : bases) base_tuple[i++] = py::reinterpret_borrow<py::object>(b);
  const std::string qualified = std::string("hisnet.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base_tuple.ptr(), nullptr);
  if (cls == nullptr) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(cls));
  return cls;
}

}  // namespace

void register_errors(py::module_& m) {
  Classes& c = g_classes;
  c.error = make_class(m, "Error", {PyExc_Exception}, "Any error hisnet reports.");
  c.user = make_class(m, "UserError", {c.error, PyExc_ValueError},
                      "Bad input: the message names the option, file, parameter or value.");
  c.internal = make_class(m, "InternalError", {c.error, PyExc_RuntimeError},
                          "A bug in hisnet, or a solver or compiler that failed.");
  c.parse = make_class(m, "ParseError", {c.user},
                       "Text that does not parse; the message gives file, line and column.");
  c.value = make_class(m, "ValueError", {c.user}, "A value out of its allowed range.");
  c.parameter = make_class(m, "ParameterError", {c.value},
                           "A vehicle or element parameter out of range: name, value, range.");
  c.option = make_class(m, "OptionError", {c.value},
                        "A load-case or search option out of range: name, value, range.");
  c.topology = make_class(m, "TopologyError", {c.user}, "A network that is not connected.");
  c.singular = make_class(m, "SingularNetworkError", {c.user},
                          "A network without an impedance, or a response that cannot be computed.");
  c.model = make_class(m, "ModelError", {c.user}, "A model or state space that is inconsistent.");

  py::register_exception_translator([](std::exception_ptr p) {
    const Classes& k = g_classes;
    // Most derived first.
    try {
      if (p) std::rethrow_exception(p);
    } catch (const runtime::ParameterError& e) {
      PyErr_SetString(k.parameter, e.what());
    } catch (const runtime::OptionError& e) {
      PyErr_SetString(k.option, e.what());
    } catch (const ParseError& e) {
      PyErr_SetString(k.parse, e.what());
    } catch (const ValueError& e) {
      PyErr_SetString(k.value, e.what());
    } catch (const TopologyError& e) {
      PyErr_SetString(k.topology, e.what());
    } catch (const SingularNetworkError& e) {
      PyErr_SetString(k.singular, e.what());
    } catch (const runtime::ModelError& e) {
      PyErr_SetString(k.model, e.what());
    } catch (const UserError& e) {
      PyErr_SetString(k.user, e.what());
    } catch (const InternalError& e) {
      PyErr_SetString(k.internal, e.what());
    } catch (const Error& e) {
      PyErr_SetString(k.error, e.what());
    } catch (const nlohmann::json::exception& e) {
      // Not from hisnet's error hierarchy: the program reports these as internal errors too.
      PyErr_SetString(k.internal, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(k.internal, e.what());
    } catch (const CLI::ParseError& e) {
      // An option the command does not have, or a value CLI11's validators refuse.
      PyErr_SetString(k.user, e.what());
    }
  });
}

}  // namespace hisnet::python
