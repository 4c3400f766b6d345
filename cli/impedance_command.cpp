#include "cli/impedance_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/network_input.h"
#include "network/errors.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/polynomial_form.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::cli {

namespace {

struct ImpedanceOptions {
  std::string network;
  std::vector<std::string> set;
  std::string eval;
  bool json = false;
  bool latex = false;
};

std::string poly_text(const GiNaC::ex& e) {
  return symbolic::PolynomialForm::from_ex(e).to_string();
}

// Bindings: values written in the netlist, then --set (which must name known parameters).
std::map<std::string, double> bind_values(const Netlist& net, const std::vector<std::string>& set) {
  std::map<std::string, double> values;
  for (const auto& [name, v] : net.bound_values()) values[name] = v;
  const auto params = net.parameter_names();
  {
    for (const auto& [name, v] : parse_assignment_list(set, "--set")) {
      if (std::find(params.begin(), params.end(), name) == params.end()) {
        std::string list;
        for (const auto& p : params) list += (list.empty() ? "" : ", ") + p;
        throw ValueError("--set " + name + ": the network has no parameter '" + name +
                         "'; its parameters are " + list);
      }
      check_element_value(name, net.parameter_kind(name), v);
      values[name] = v;
    }
  }
  return values;
}

// A series-parallel expression always goes through the series-parallel algebra (O(k log k) in
// its size); only a netlist file needs nodal analysis (exponential in its node count).
symbolic::ImpedanceMatrix closed_form(const NetworkInput& in, symbolic::SymbolTable& symbols) {
  if (!in.expression) return symbolic::nodal_impedance(in.netlist, symbols);
  symbolic::ImpedanceMatrix z;
  z.ports = in.netlist.port_names();
  z.parameters = in.netlist.parameter_names();
  z.Z = {{symbolic::sp_impedance(*in.expression, symbols)}};
  return z;
}

void run_impedance(const ImpedanceOptions& o) {
  const NetworkInput in = read_network_argument(o.network);
  const auto values = bind_values(in.netlist, o.set);
  symbolic::SymbolTable symbols;
  const symbolic::ImpedanceMatrix z = closed_form(in, symbols);
  const size_t k = z.ports.size();
  std::vector<std::vector<std::complex<double>>> value;
  if (!o.eval.empty()) {
    const std::complex<double> s = parse_complex(o.eval);
    value.assign(k, std::vector<std::complex<double>>(k));
    for (size_t i = 0; i < k; ++i) {
      for (size_t j = 0; j < k; ++j)
        value[i][j] = symbolic::evaluate(z.Z[i][j], symbols, values, s);
    }
  }
  if (o.json) {
    nlohmann::ordered_json j;
    j["ports"] = z.ports;
    j["parameters"] = z.parameters;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (size_t a = 0; a < k; ++a) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (size_t b = 0; b < k; ++b) {
        row.push_back({{"num", poly_text(z.Z[a][b].num)}, {"den", poly_text(z.Z[a][b].den)}});
      }
      rows.push_back(row);
    }
    j["Z"] = rows;
    if (!value.empty()) {
      nlohmann::ordered_json vrows = nlohmann::ordered_json::array();
      for (size_t a = 0; a < k; ++a) {
        nlohmann::ordered_json row = nlohmann::ordered_json::array();
        for (size_t b = 0; b < k; ++b) row.push_back({value[a][b].real(), value[a][b].imag()});
        vrows.push_back(row);
      }
      j["value"] = vrows;
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "network: " << in.label << "\n";
  std::string plist;
  for (const auto& p : z.parameters) plist += (plist.empty() ? "" : ", ") + p;
  std::cout << "parameters: " << plist << "\n";
  for (size_t a = 0; a < k; ++a) {
    for (size_t b = 0; b < k; ++b) {
      const auto& f = z.Z[a][b];
      const std::string label = "Z[" + z.ports[a] + "," + z.ports[b] + "]";
      if (o.latex) {
        std::cout << label << " = \\frac{" << symbolic::PolynomialForm::from_ex(f.num).to_latex()
                  << "}{" << symbolic::PolynomialForm::from_ex(f.den).to_latex() << "}\n";
      } else {
        std::cout << label << " = (" << poly_text(f.num) << ") / (" << poly_text(f.den) << ")\n";
      }
      if (!value.empty()) {
        std::cout << fmt::format("    at s = {}: {:.10g} {} {:.10g}j\n", o.eval, value[a][b].real(),
                                 value[a][b].imag() < 0 ? "-" : "+", std::abs(value[a][b].imag()));
      }
    }
  }
}

}  // namespace

void add_impedance_command(CLI::App& app) {
  auto opts = std::make_shared<ImpedanceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "impedance", "Closed-form port impedance matrix Z(s) of a network (pressure = Z * flow)");
  cmd->add_option("network", opts->network,
                  "series-parallel expression such as 'R + (I | C)', or a netlist file")
      ->required();
  cmd->add_option("--set", opts->set, "parameter values NAME=VALUE[,NAME=VALUE...] in SI units");
  cmd->add_option("--eval", opts->eval, "evaluate at complex s, e.g. 0+9.42j");
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->add_flag("--latex", opts->latex, "print the closed form as LaTeX");
  cmd->callback([opts]() { run_impedance(*opts); });
}

void add_demo_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("demo", "Print the benchmark pipeline's Z(s) (docs/MODEL.md §3.2)");
  cmd->callback([]() {
    const char* text =
        "# Pipeline A of the benchmark HIS (docs/MODEL.md §3.2)\n"
        "R_Au A1 nA 2.5e8\n"
        "R_Al A2 nA 2.5e8\n"
        "R_Aa nA nC 1e8\n"
        "C_A nC 0 3.7e-10\n"
        "port A1 A1\n"
        "port A2 A2\n";
    const Netlist net = Netlist::parse(text, "<benchmark pipeline A>");
    symbolic::SymbolTable symbols;
    const auto z = symbolic::nodal_impedance(net, symbols);
    std::map<std::string, double> values;
    for (const auto& [n, v] : net.bound_values()) values[n] = v;
    std::cout << "Benchmark pipeline A (ports A1 = left-upper, A2 = right-lower chamber):\n"
              << text << "\n";
    const std::complex<double> s(0, 2 * M_PI * 1.5);
    for (size_t a = 0; a < 2; ++a) {
      for (size_t b = 0; b < 2; ++b) {
        const auto v = symbolic::evaluate(z.Z[a][b], symbols, values, s);
        std::cout << "Z[" << z.ports[a] << "," << z.ports[b] << "] = (" << poly_text(z.Z[a][b].num)
                  << ") / (" << poly_text(z.Z[a][b].den) << ")\n"
                  << fmt::format("    at 1.5 Hz: {:.6g} {} {:.6g}j Pa s/m^3\n", v.real(),
                                 v.imag() < 0 ? "-" : "+", std::abs(v.imag()));
      }
    }
  });
}

}  // namespace hisnet::cli
