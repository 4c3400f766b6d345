#include "codegen/models/port_generator.h"

#include "codegen/ir_builder.h"
#include "codegen/models/derivation_count.h"
#include "codegen/spec_hash.h"
#include "codegen/version.h"
#include "network/errors.h"

namespace hisnet::codegen {

namespace {

std::vector<GiNaC::symbol> input_symbols(const PortModelDerivation& d) {
  std::vector<GiNaC::symbol> out;
  for (const auto& n : d.input_names) out.push_back(d.symbols->at(n));
  return out;
}

// The coefficients of one pipeline in evaluator order, with their names.
std::vector<GiNaC::ex> pipeline_outputs(const symbolic::PipelineOperator& h,
                                        std::vector<std::string>& names) {
  std::vector<GiNaC::ex> out;
  for (int k = 0; k <= h.deg_den(); ++k) {
    out.push_back(h.den.coefficient(k));
    names.push_back("den[" + std::to_string(k) + "]");
  }
  const std::size_t ports = h.ports.size();
  for (std::size_t i = 0; i < ports; ++i) {
    for (std::size_t j = i; j < ports; ++j) {
      for (int k = 0; k <= h.deg_num(); ++k) {
        out.push_back(h.num[i][j].coefficient(k));
        names.push_back("num[" + h.ports[i] + "][" + h.ports[j] + "][" + std::to_string(k) + "]");
      }
    }
  }
  return out;
}

EvaluatorFunction layout_function(const PortModelDerivation& d) {
  std::vector<GiNaC::ex> values{GiNaC::ex(static_cast<int>(d.pipelines.size()))};
  std::vector<std::string> names{"pipelines"};
  for (std::size_t k = 0; k < d.pipelines.size(); ++k) {
    const auto& h = d.operators[k];
    const std::string p = "pipeline" + std::to_string(k) + ".";
    values.push_back(static_cast<int>(h.ports.size()));
    values.push_back(h.deg_den());
    values.push_back(h.deg_num());
    names.insert(names.end(), {p + "ports", p + "deg_den", p + "deg_num"});
    for (std::size_t i = 0; i < h.ports.size(); ++i) {
      values.push_back(static_cast<int>(d.pipelines[k].chambers[i]));
      names.push_back(p + "chamber[" + h.ports[i] + "]");
    }
  }
  return {"layout", lower({}, values), {}, names};
}

}  // namespace

PortModelDerivation derive_port_model(const Netlist& netlist,
                                      const symbolic::NodalOptions& options) {
  PortModelDerivation d;
  d.pipelines = host_pipelines(netlist);
  count_symbolic_derivation();
  d.symbols = std::make_shared<symbolic::SymbolTable>();
  d.input_names = netlist.parameter_names();
  for (const auto& n : d.input_names) (void)d.symbols->get(n);  // inputs first: stable serials
  for (std::size_t k = 0; k < d.pipelines.size(); ++k) {
    try {
      d.operators.push_back(
          symbolic::pipeline_operator(d.pipelines[k].netlist, *d.symbols, options));
    } catch (const SingularNetworkError& e) {
      throw SingularNetworkError(netlist.source() + ": " + pipeline_label(d.pipelines[k], k) +
                                 " has no impedance: " + e.what());
    } catch (const ValueError& e) {
      throw ValueError(netlist.source() + ": " + pipeline_label(d.pipelines[k], k) + ": " +
                       e.what());
    }
  }
  return d;
}

std::vector<EvaluatorFunction> port_functions(const PortModelDerivation& d) {
  const auto inputs = input_symbols(d);
  std::vector<int> columns;
  for (std::size_t j = 0; j < inputs.size(); ++j) columns.push_back(static_cast<int>(j));
  std::vector<EvaluatorFunction> out;
  for (std::size_t k = 0; k < d.operators.size(); ++k) {
    std::vector<std::string> names;
    const auto outputs = pipeline_outputs(d.operators[k], names);
    EvaluatorFunction fn{"pipeline" + std::to_string(k), lower(inputs, outputs, {.horner = true}),
                         d.input_names, names};
    fn.jacobian =
        JacobianFunction{lower_jacobian(inputs, outputs, columns, {.horner = true}), columns};
    out.push_back(std::move(fn));
  }
  out.push_back(layout_function(d));
  return out;
}

std::string port_structure_key(const Netlist& netlist) {
  Netlist structure;
  for (NetlistElement e : netlist.elements()) {
    e.value.reset();
    structure.add_element(std::move(e));
  }
  for (const auto& p : netlist.ports()) structure.add_port(p);
  return "ports\n" + structure.to_text();
}

std::string port_symbol_prefix(const std::string& structure_key) {
  const std::string tag = spec_hash(structure_key, kGeneratorVersion);
  return "hisnet_ports" + tag.substr(tag.find(':') + 1) + "_";
}

std::string port_model_source(const PortModelDerivation& d, const std::string& structure_key) {
  EmitOptions opts;
  opts.spec_path = "pipelines.net";
  opts.spec_text = structure_key;
  opts.regenerate_command = "(compiled on demand by hisnet; not checked in)";
  opts.symbol_prefix = port_symbol_prefix(structure_key);
  opts.cpp_namespace =
      "hisnet::generated::" + opts.symbol_prefix.substr(0, opts.symbol_prefix.size() - 1);
  return emit_source(opts, port_functions(d));
}

}  // namespace hisnet::codegen
