#include "codegen/models/port_model.h"

#include <algorithm>
#include <map>

#include "codegen/models/library_loading.h"
#include "codegen/models/model_cache.h"
#include "codegen/models/port_generator.h"
#include "network/errors.h"
#include "network/host_pipelines.h"

namespace hisnet::codegen {

namespace {

// The pipelines as the library's layout function describes them; InternalError when they are not
// the netlist's (a record of another structure).
std::vector<runtime::PipelineEvaluator> loaded_pipelines(const runtime::jit::CompiledLibrary& lib,
                                                         const std::string& prefix,
                                                         const std::vector<HostPipeline>& expected,
                                                         const std::string& what) {
  const auto layout_fn = exported_function(lib, prefix + "layout");
  std::size_t count = 1;
  for (const auto& p : expected) count += 3 + p.chambers.size();
  std::vector<double> layout(count + 1, -1.0);
  layout_fn(nullptr, layout.data());
  const auto bad = [&] {
    return InternalError("the compiled pipeline evaluators of " + what +
                         " do not describe its pipelines (a stale cache record?)");
  };
  if (layout[0] != static_cast<double>(expected.size())) throw bad();
  std::vector<runtime::PipelineEvaluator> out;
  std::size_t at = 1;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    runtime::PipelineEvaluator e;
    e.shape.ports = static_cast<int>(layout[at]);
    e.shape.deg_den = static_cast<int>(layout[at + 1]);
    e.shape.deg_num = static_cast<int>(layout[at + 2]);
    at += 3;
    if (e.shape.ports != static_cast<int>(expected[k].chambers.size())) throw bad();
    for (const HostChamber c : expected[k].chambers) {
      if (layout[at++] != static_cast<double>(static_cast<int>(c))) throw bad();
      if (is_corner_chamber(c)) {  // a full-car host's (issue 17)
        e.corner_chambers.push_back(
            {static_cast<runtime::full_car::Corner>(chamber_corner(c)), chamber_is_upper(c)});
      } else {
        e.chambers.push_back(static_cast<runtime::Chamber>(static_cast<int>(c)));
      }
    }
    const std::string symbol = prefix + "pipeline" + std::to_string(k);
    e.values = exported_function(lib, symbol);
    e.jacobian = exported_function(lib, symbol + "_jacobian");
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<runtime::PortParameter> parameters_of(const SitePlacement& placement) {
  const Netlist& n = placement.netlist;
  std::map<std::string, double> values;
  for (const auto& [name, v] : n.bound_values()) values[name] = v;
  const auto vehicle = runtime::VehicleParameters::names();
  std::vector<runtime::PortParameter> out;
  for (const auto& name : n.parameter_names()) {
    runtime::PortParameter p;
    p.name = name;
    p.kind = n.parameter_kind(name);
    const auto& design = placement.design_parameters;
    if (std::find(design.begin(), design.end(), name) != design.end()) {
      p.role = runtime::PortParameterRole::Design;
    } else if (std::find(vehicle.begin(), vehicle.end(), name) != vehicle.end()) {
      p.role = runtime::PortParameterRole::Vehicle;
      p.vehicle_parameter = name;
    }
    if (auto it = values.find(name); it != values.end()) p.default_value = it->second;
    out.push_back(std::move(p));
  }
  return out;
}

std::string sites_text(const std::vector<std::string>& sites) {
  std::string out;
  for (const auto& s : sites) out += (out.empty() ? "" : ",") + s;
  return out;
}

}  // namespace

runtime::PortNetworkModel port_model(const SitePlacement& placement, const std::string& expr,
                                     const PortModelOptions& options) {
  const Netlist& netlist = placement.netlist;
  const auto pipelines = host_pipelines(netlist);  // checks the host before any other work
  const std::string key = port_structure_key(netlist);
  const std::string what = expr;
  const std::string id = options.id.empty() ? expr : options.id;
  auto parameters = parameters_of(placement);
  runtime::PortNetworkModel::check_parameters(id, expr, parameters);  // before any compile
  CachedEvaluator record;
  runtime::jit::CompiledLibrary lib = [&] {
    if (auto hit = find_cached_evaluator(options.jit, key)) {
      record = std::move(*hit);
      return compile_evaluators(record.source, record.symbol_prefix, options.jit,
                                "the pipeline evaluators of " + what);
    }
    const PortModelDerivation d = derive_port_model(netlist);  // the one derivation
    record.symbol_prefix = port_symbol_prefix(key);
    record.inputs = d.input_names;
    record.has_jacobian = true;
    auto built = compile_evaluators(port_model_source(d, key), record.symbol_prefix, options.jit,
                                    "the pipeline evaluators of " + what);
    record_cached_evaluator(options.jit, key, record, built);
    return built;
  }();
  if (record.inputs != netlist.parameter_names()) {
    throw InternalError("the compiled pipeline evaluators of " + what +
                        " read other parameters (a stale cache record?)");
  }
  auto evaluators = loaded_pipelines(lib, record.symbol_prefix, pipelines, what);
  return runtime::PortNetworkModel(id, expr, key, std::move(parameters), std::move(evaluators),
                                   std::make_shared<runtime::jit::CompiledLibrary>(lib));
}

runtime::PortNetworkModel port_model(const Netlist& host, const std::vector<std::string>& replace,
                                     const SpNetwork& candidate, const PortModelOptions& options) {
  const SitePlacement placement = place_at_sites(host, replace, candidate, options.placement);
  return port_model(
      placement,
      candidate.to_string() + " at " + sites_text(placement.sites) + " of " + host.source(),
      options);
}

runtime::PortNetworkModel port_model(const Netlist& host, const std::vector<std::string>& replace,
                                     const Netlist& candidate, const PortModelOptions& options) {
  const SitePlacement placement = place_at_sites(host, replace, candidate, options.placement);
  return port_model(placement,
                    "netlist " + candidate.source() + " at " + sites_text(placement.sites) +
                        " of " + host.source(),
                    options);
}

runtime::PortNetworkModel port_model(const Netlist& host, const PortModelOptions& options) {
  SitePlacement placement;
  placement.netlist = host;
  placement.mirrored = false;
  return port_model(placement, "host " + host.source(), options);
}

}  // namespace hisnet::codegen
