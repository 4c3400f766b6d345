// The Python module `hisnet` (pybind11): the network parser, impedance, enumerate, tf and
// Bode data, the state space and time responses as NumPy arrays, and design studies, with
// hisnet's errors as Python exceptions (python/errors.h). docs/PYTHON.md is its guide.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "cli/bode_grid.h"
#include "cli/network_input.h"
#include "network/element.h"
#include "python/bound_model.h"
#include "python/command_options.h"
#include "python/command_runner.h"
#include "python/errors.h"
#include "runtime/models/transfer_matrix.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hisnet::python {

namespace {

// The keywords of the model, as opposed to those of a load case (Model.simulate).
const std::vector<std::string> kModelKeywords{
    "values", "vehicle", "host", "replace", "no_mirror", "port_model", "values_per_site"};

bool is_model_keyword(const std::string& key) {
  for (const auto& k : kModelKeywords) {
    if (k == key) return true;
  }
  return false;
}

// Model(network, values=..., vehicle=..., host=..., ...) as `hisnet ss` options; `values` is
// --set (vehicle parameters and element values by name).
std::vector<std::string> model_options(const std::string& network, const py::dict& kwargs) {
  std::vector<std::string> args{"--network", network};
  py::dict rest;
  for (const auto& [key, value] : kwargs) {
    const std::string k = py::str(key).cast<std::string>();
    if (k == "values") {
      if (!value.is_none()) {
        args.push_back("--set");
        args.push_back(option_text(value, "values"));
      }
    } else {
      rest[key] = value;
    }
  }
  append_options(rest, args);
  return args;
}

// Splits module-level keywords into the model's and the rest.
std::pair<py::dict, py::dict> split_model_keywords(const py::kwargs& kwargs) {
  py::dict model, rest;
  for (const auto& [key, value] : kwargs) {
    (is_model_keyword(py::str(key).cast<std::string>()) ? model : rest)[key] = value;
  }
  return {model, rest};
}

std::shared_ptr<BoundModel> make_model(const std::string& network, const py::dict& kwargs) {
  return std::make_shared<BoundModel>(model_options(network, kwargs));
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

std::string run_json_command(std::vector<std::string> args, const py::dict& kwargs) {
  append_options(kwargs, args);
  std::string text;
  {
    py::gil_scoped_release release;  // design runs for minutes; other Python threads go on
    text = run_command(args);
  }
  return text;
}

py::dict state_space_dict(const runtime::StateSpace& ss) {
  const Eigen::VectorXcd p = runtime::poles(ss);
  const runtime::Stability verdict = runtime::stability(p);
  return py::dict("A"_a = ss.A, "B"_a = ss.B, "C"_a = ss.C, "D"_a = ss.D, "D1"_a = ss.D1,
                  "state_names"_a = ss.state_names, "input_names"_a = ss.input_names,
                  "output_names"_a = ss.output_names, "poles"_a = p,
                  "stable"_a = verdict == runtime::Stability::kStable,
                  "marginal"_a = verdict == runtime::Stability::kMarginal);
}

// NumPy views of a simulation's histories, all owned by one capsule holding the run: no copy.
py::dict simulation_dict(std::shared_ptr<cli::SimulationRun> run) {
  auto* holder = new std::shared_ptr<cli::SimulationRun>(run);
  const py::capsule owner(
      holder, [](void* p) { delete static_cast<std::shared_ptr<cli::SimulationRun>*>(p); });
  const runtime::SimulationResult& r = run->result;
  const runtime::InputHistory& h = run->history;
  const auto n = static_cast<py::ssize_t>(r.time.size());
  constexpr py::ssize_t d = sizeof(double);
  // Eigen is column-major: outputs (samples x outputs) has samples contiguous; u and du
  // (inputs x samples) have the inputs of one sample contiguous.
  const auto samples_by = [&](const Eigen::MatrixXd& m) {
    return py::array_t<double>({n, static_cast<py::ssize_t>(m.cols())}, {d, d * n}, m.data(),
                               owner);
  };
  const auto transposed = [&](const Eigen::MatrixXd& m) {
    const auto rows = static_cast<py::ssize_t>(m.rows());
    return py::array_t<double>({n, rows}, {d * rows, d}, m.data(), owner);
  };
  py::dict peak, rms;
  for (std::size_t i = 0; i < run->metrics.names.size(); ++i) {
    peak[py::str(run->metrics.names[i])] = run->metrics.peak_abs[static_cast<Eigen::Index>(i)];
    rms[py::str(run->metrics.names[i])] = run->metrics.rms[static_cast<Eigen::Index>(i)];
  }
  return py::dict("t"_a = py::array_t<double>({n}, {d}, r.time.data(), owner),
                  "u"_a = transposed(h.u), "du"_a = transposed(h.du), "y"_a = samples_by(r.outputs),
                  "input_names"_a = run->ss.input_names, "output_names"_a = r.output_names,
                  "peak"_a = peak, "rms"_a = rms, "step"_a = h.step);
}

py::array_t<std::complex<double>> tf_array(
    const BoundModel& m,
    const py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>& s,
    int output, int input) {
  py::array_t<std::complex<double>> out(std::vector<py::ssize_t>(s.shape(), s.shape() + s.ndim()));
  m.tf(s.data(), out.mutable_data(), static_cast<std::size_t>(s.size()), output, input);
  return out;
}

// A Python number gives a complex; anything else (a NumPy array of any size and dtype, a list,
// a tuple, a NumPy scalar) an array of its shape. One entry point, so that pybind11's overload
// fallback cannot turn a size-1 array into a scalar.
py::object tf_any(const BoundModel& m, const py::object& s, int output, int input) {
  if (PyComplex_CheckExact(s.ptr()) || PyFloat_CheckExact(s.ptr()) || PyLong_CheckExact(s.ptr())) {
    return py::cast(m.tf(s.cast<std::complex<double>>(), output, input));
  }
  using Points = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>;
  const Points points = Points::ensure(s);
  if (!points) throw py::error_already_set();  // not convertible to complex numbers
  return tf_array(m, points, output, input);
}

py::dict bode(const BoundModel& m, double fmin, double fmax, int n, const std::string& output,
              const std::string& input) {
  const cli::BodeGrid grid{fmin, fmax, n};
  grid.validate("bode(fmin=" + option_text(py::float_(fmin), "fmin") + ", fmax=" +
                option_text(py::float_(fmax), "fmax") + ", n=" + std::to_string(n) + ")");
  const int out = runtime::transfer_output_index(output);
  const int in = runtime::transfer_input_index(input);
  const std::vector<double> f = grid.frequencies();
  py::array_t<double> freq(static_cast<py::ssize_t>(f.size())), magnitude(freq.size()),
      phase(freq.size());
  py::array_t<std::complex<double>> value(freq.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    const std::complex<double> v = m.tf({0.0, 2.0 * M_PI * f[k]}, out, in);
    freq.mutable_at(k) = f[k];
    value.mutable_at(k) = v;
    magnitude.mutable_at(k) = std::abs(v);
    phase.mutable_at(k) = std::arg(v) * 180.0 / M_PI;
  }
  return py::dict("f"_a = freq, "magnitude"_a = magnitude, "phase_deg"_a = phase, "value"_a = value,
                  "output"_a = output, "input"_a = input);
}

std::vector<std::string> simulate_options(const std::string& scenario, const py::dict& kwargs) {
  std::vector<std::string> args{"--scenario", scenario};
  append_options(kwargs, args);
  return args;
}

}  // namespace

}  // namespace hisnet::python

PYBIND11_MODULE(hisnet, m) {
  using hisnet::python::BoundModel;
  namespace hp = hisnet::python;
  m.doc() =
      "hisnet: hydraulic interconnected suspensions by network synthesis (docs/PYTHON.md).\n"
      "parse, impedance, enumerate, Model (tf, bode, ss, simulate), tf, bode, ss, simulate, "
      "design, run.";
  m.attr("__version__") = HISNET_VERSION;
  hp::register_errors(m);
  // NumPy now, with the GIL held by the import: pybind11 2.10 looks NumPy up at the first array
  // it makes, and two threads making their first arrays at once would deadlock there (one
  // waiting for the lookup with the GIL, the other importing NumPy without it).
  py::module_::import("numpy");
  (void)py::array_t<double>(0);

  py::class_<hisnet::cli::NetworkInput>(m, "Network",
                                        "A parsed network: a series-parallel expression or a "
                                        "netlist (hisnet.parse).")
      .def_property_readonly("label", [](const hisnet::cli::NetworkInput& n) { return n.label; })
      .def_property_readonly(
          "expression",
          [](const hisnet::cli::NetworkInput& n) -> py::object {
            if (!n.expression) return py::none();
            return py::str(n.expression->to_string());
          },
          "The series-parallel expression in hisnet's own form, or None for a netlist.")
      .def_property_readonly(
          "ports", [](const hisnet::cli::NetworkInput& n) { return n.netlist.port_names(); })
      .def_property_readonly(
          "parameters",
          [](const hisnet::cli::NetworkInput& n) { return n.netlist.parameter_names(); })
      .def_property_readonly(
          "kinds",
          [](const hisnet::cli::NetworkInput& n) {
            py::dict kinds;
            for (const auto& p : n.netlist.parameter_names()) {
              kinds[py::str(p)] = std::string(1, hisnet::kind_letter(n.netlist.parameter_kind(p)));
            }
            return kinds;
          },
          "Parameter name -> 'R', 'I' or 'C'.")
      .def_property_readonly(
          "values",
          [](const hisnet::cli::NetworkInput& n) {
            py::dict values;
            for (const auto& [name, v] : n.netlist.bound_values()) values[py::str(name)] = v;
            return values;
          },
          "The values the netlist binds (none for an expression).")
      .def_property_readonly("nodes",
                             [](const hisnet::cli::NetworkInput& n) { return n.netlist.nodes(); })
      .def_property_readonly(
          "netlist", [](const hisnet::cli::NetworkInput& n) { return n.netlist.to_text(); },
          "The network as netlist text (specs/netlist.md).")
      .def("__str__",
           [](const hisnet::cli::NetworkInput& n) {
             return n.expression ? n.expression->to_string() : n.label;
           })
      .def("__repr__", [](const hisnet::cli::NetworkInput& n) {
        return "hisnet.Network('" + (n.expression ? n.expression->to_string() : n.label) + "')";
      });

  m.def("parse", &hisnet::cli::read_network_argument, "network"_a,
        "Parses a series-parallel expression ('R | (I + C)') or reads a netlist file (a path, "
        "or a name ending in .net). Raises ParseError with file, line and column.");

  py::class_<BoundModel, std::shared_ptr<BoundModel>>(
      m, "Model",
      "One network's half-car at given values: Model(network='R', values=None, vehicle=None, "
      "host=None, replace=None, no_mirror=False, port_model=False, values_per_site=False). "
      "network: R (the benchmark), an id such as N17, an expression, or a netlist file; values: "
      "a dict of vehicle parameters and element values (as --set).")
      .def(py::init([](const std::string& network, const py::kwargs& kwargs) {
             for (const auto& [key, value] : kwargs) {
               const std::string k = py::str(key).cast<std::string>();
               if (!hp::is_model_keyword(k)) {
                 throw hisnet::ValueError("Model: unknown keyword '" + k +
                                          "'; the keywords are values, vehicle, host, replace, "
                                          "no_mirror, port_model, values_per_site");
               }
             }
             return hp::make_model(network, kwargs);
           }),
           "network"_a = "R")
      .def_property_readonly("id", [](const BoundModel& b) { return b.model().id(); })
      .def_property_readonly("expression", [](const BoundModel& b) { return b.model().expr(); })
      .def_property_readonly("parameters",
                             [](const BoundModel& b) { return b.model().parameters(); })
      .def_property_readonly(
          "values",
          [](const BoundModel& b) {
            py::dict values;
            for (const auto& [name, v] : b.values()) values[py::str(name)] = v;
            return values;
          },
          "Every parameter of the model with its bound value (defaults filled in).")
      .def_property_readonly("is_port_model",
                             [](const BoundModel& b) { return b.model().is_port_model(); })
      .def(
          "tf",
          [](const BoundModel& b, const py::object& s, const std::string& output,
             const std::string& input) {
            return hp::tf_any(b, s, hisnet::runtime::transfer_output_index(output),
                              hisnet::runtime::transfer_input_index(input));
          },
          "s"_a, "output"_a = "F_R", "input"_a = "z_rR",
          "H_output,input(s) at one complex s (a Python complex, float or int: returns complex), "
          "or at each s of an array or list (returns complex128 of the same shape, size 1 "
          "included).")
      .def("bode", &hp::bode, "fmin"_a, "fmax"_a, "n"_a, "output"_a = "F_R", "input"_a = "z_rR",
           "Bode data on n log-spaced frequencies (Hz): dict f, magnitude, phase_deg, value.")
      .def(
          "ss", [](const BoundModel& b) { return hp::state_space_dict(b.state_space()); },
          "The state space x' = A x + B u, y = C x + D u + D1 u': dict A, B, C, D, D1 (float64), "
          "state_names, input_names, output_names, poles (complex128), stable, marginal.")
      .def(
          "simulate",
          [](const BoundModel& b, const std::string& scenario, const py::kwargs& kwargs) {
            return hp::simulation_dict(b.simulate(hp::simulate_options(scenario, kwargs)));
          },
          "scenario"_a,
          "One time response from rest: scenario 'bump', 'fishhook' or 'road'; keywords are "
          "simulate's load-case options (step=1e-3, bump_height=0.05, road_class='C', ...). "
          "dict t (n,), u and du (n, 3), y (n, 9) as zero-copy float64 arrays, input_names, "
          "output_names, peak, rms, step.")
      .def("__repr__",
           [](const BoundModel& b) { return "hisnet.Model('" + b.model().expr() + "')"; });

  m.def(
      "tf",
      [](const std::string& network, const py::object& s, const std::string& output,
         const std::string& input, const py::kwargs& kwargs) {
        return py::cast(hp::make_model(network, kwargs))
            .attr("tf")(s, "output"_a = output, "input"_a = input);
      },
      "network"_a, "s"_a, "output"_a = "F_R", "input"_a = "z_rR",
      "Model(network, **model keywords).tf(s, output, input).");
  m.def(
      "bode",
      [](const std::string& network, double fmin, double fmax, int n, const std::string& output,
         const std::string& input, const py::kwargs& kwargs) {
        return hp::bode(*hp::make_model(network, kwargs), fmin, fmax, n, output, input);
      },
      "network"_a, "fmin"_a, "fmax"_a, "n"_a, "output"_a = "F_R", "input"_a = "z_rR",
      "Model(network, **model keywords).bode(fmin, fmax, n, output, input).");
  m.def(
      "ss",
      [](const std::string& network, const py::kwargs& kwargs) {
        return hp::state_space_dict(hp::make_model(network, kwargs)->state_space());
      },
      "network"_a = "R", "Model(network, **model keywords).ss().");
  m.def(
      "simulate",
      [](const std::string& network, const std::string& scenario, const py::kwargs& kwargs) {
        const auto [model_kw, case_kw] = hp::split_model_keywords(kwargs);
        return hp::simulation_dict(
            hp::make_model(network, model_kw)->simulate(hp::simulate_options(scenario, case_kw)));
      },
      "network"_a, "scenario"_a,
      "Model(network, **model keywords).simulate(scenario, **load-case keywords).");
  m.def(
      "impedance",
      [](const std::string& network, const py::object& values, const py::object& s,
         const py::kwargs& kwargs) {
        std::vector<std::string> args{"impedance", network, "--json"};
        if (!values.is_none()) {
          args.push_back("--set");
          args.push_back(hp::option_text(values, "values"));
        }
        if (!s.is_none()) {
          const auto z = s.cast<std::complex<double>>();
          args.push_back("--eval");
          args.push_back(hisnet::cli::format_complex(z));
        }
        return hp::json_loads(hp::run_json_command(args, kwargs));
      },
      "network"_a, "values"_a = py::none(), "s"_a = py::none(),
      "The closed-form port impedance matrix Z(s) of a network (`hisnet impedance --json`): "
      "ports, parameters, the closed forms, and with s (and values) its value.");
  m.def(
      "enumerate",
      [](const std::string& elements, const py::kwargs& kwargs) {
        return hp::json_loads(
            hp::run_json_command({"enumerate", "--elements", elements, "--json"}, kwargs));
      },
      "elements"_a = "R=1,I=1,C=1",
      "The candidate catalogue of an element content (`hisnet enumerate --json`); keywords are "
      "enumerate's options (exact=True, limit=10, accumulator=True, ...).");
  m.def(
      "design",
      [](const py::kwargs& kwargs) {
        py::dict options;
        bool plots = false;
        for (const auto& [key, value] : kwargs) {
          const std::string k = py::str(key).cast<std::string>();
          if (k == "plots") {
            plots = value.cast<bool>();
          } else if (k == "only" &&
                     (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))) {
            options[key] = hp::option_text(value, "--only");  // one option: ids joined by ','
          } else {
            options[key] = value;
          }
        }
        std::vector<std::string> args{"design", "--json"};
        if (!plots) args.push_back("--no-plots");
        return hp::json_loads(hp::run_json_command(args, options));
      },
      "Runs a design study (`hisnet design --json`) and returns its report (report.json) as "
      "Python objects. Keywords are design's options: elements='R=1,I=1,C=1', out='hisnet-out', "
      "seed=1, threads=2, only='N15,N17', fresh=True, plots=False (default here), ...");
  // The benchmark's hook (bench/python_binding_bench.py): the C++ calls behind Model.tf, .ss
  // and .simulate timed in a C++ loop inside this process (its allocator and caches), so that
  // Python's time per call minus this is the binding's cost alone.
  m.def(
      "_native_seconds_per_call",
      [](const BoundModel& b, const std::string& what, int calls,
         const std::vector<std::string>& case_options) {
        if (calls < 1)
          throw hisnet::ValueError("calls = " + std::to_string(calls) + " must be >= 1");
        volatile double sink = 0;
        const auto start = std::chrono::steady_clock::now();
        if (what == "tf") {
          const int out = hisnet::runtime::transfer_output_index("F_R");
          const int in = hisnet::runtime::transfer_input_index("z_rR");
          for (int k = 0; k < calls; ++k) sink = sink + b.tf({0.0, 9.42}, out, in).real();
        } else if (what == "ss") {
          for (int k = 0; k < calls; ++k) {
            const hisnet::runtime::StateSpace ss = b.state_space();
            const Eigen::VectorXcd p = hisnet::runtime::poles(ss);
            sink = sink + ss.A(0, 0) + static_cast<double>(hisnet::runtime::stability(p));
          }
        } else if (what == "simulate") {
          for (int k = 0; k < calls; ++k) {
            sink = sink + static_cast<double>(b.simulate(case_options)->result.time.size());
          }
        } else {
          throw hisnet::ValueError("what = '" + what + "': expected tf, ss or simulate");
        }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
               calls;
      },
      "model"_a, "what"_a, "calls"_a, "case_options"_a = std::vector<std::string>{});
  m.def(
      "run",
      [](const std::vector<std::string>& args) {
        std::string text;
        {
          py::gil_scoped_release release;
          text = hp::run_command(args);
        }
        return text;
      },
      "args"_a,
      "Runs any hisnet command in this process, e.g. run(['ss', '--network', 'N17']), and "
      "returns what it printed.");
}
