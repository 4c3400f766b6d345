#include "codegen/models/model_compiler.h"

#include <map>
#include <mutex>

#include "codegen/emitter.h"
#include "codegen/models/model_generator.h"
#include "codegen/models/netlist_branch.h"
#include "codegen/spec_hash.h"
#include "network/errors.h"
#include "symbolic/half_car.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::codegen {

namespace {

runtime::jit::CompiledLibrary compile(const std::string& source, const std::string& prefix,
                                      const ModelCompilerOptions& options,
                                      const std::string& what) {
  runtime::jit::JitOptions jit = options.jit;
  jit.symbol_prefix = prefix;
  auto lib = runtime::jit::compile_and_load(source, jit);
  if (!lib.ok()) {
    throw InternalError("cannot compile the evaluator of " + what + ": " + lib.message());
  }
  return lib.value();
}

runtime::jit::EvaluatorFn function(const runtime::jit::CompiledLibrary& lib,
                                   const std::string& symbol) {
  auto f = lib.function(symbol);
  if (!f.ok()) throw InternalError("compiled library lacks " + symbol + ": " + f.message());
  return f.value();
}

// Hosts compiled in this process, by degrees (the disk cache makes later processes cheap too).
runtime::HostModel host_for(int deg_p, int deg_q, const ModelCompilerOptions& options) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, runtime::HostModel> hosts;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = hosts.find({deg_p, deg_q});
  if (it != hosts.end()) return it->second;
  const std::string name = "host_p" + std::to_string(deg_p) + "q" + std::to_string(deg_q);
  const std::string prefix = "hisnet_" + name + "_";
  const auto lib = compile(host_source(deg_p, deg_q), prefix, options, "the half-car host " + name);
  runtime::HostModel host;
  host.name = name;
  host.tf = function(lib, prefix + "tf");
  double layout[3];
  function(lib, prefix + "layout")(nullptr, layout);
  host.deg_p = deg_p;
  host.deg_q = deg_q;
  host.deg_den = static_cast<int>(layout[2]);
  host.keep_alive = std::make_shared<runtime::jit::CompiledLibrary>(lib);
  hosts.emplace(std::make_pair(deg_p, deg_q), host);
  return host;
}

}  // namespace

std::string host_source(int deg_p, int deg_q) {
  EmitOptions opts;
  const std::string name = "host_p" + std::to_string(deg_p) + "q" + std::to_string(deg_q);
  opts.spec_path = "specs/generated.json";
  opts.spec_text = "on-demand host " + name;
  opts.regenerate_command = "(compiled on demand by hisnet; not checked in)";
  opts.symbol_prefix = "hisnet_" + name + "_";
  opts.cpp_namespace = "hisnet::generated::" + name;
  return emit_source(opts, host_functions("tf", deg_p, deg_q));
}

namespace {

// The host that serves a branch operator of these degrees: the checked-in one when it is large
// enough (and compiling is not forced), else one of the needed degrees compiled on demand.
runtime::HostModel host_serving(int deg_p, int deg_q, const ModelCompilerOptions& options) {
  const runtime::HostModel builtin = runtime::NetworkModel::builtin_host();
  if (!options.force_compile && deg_p <= builtin.deg_p && deg_q <= builtin.deg_q) return builtin;
  return host_for(std::max(deg_p, builtin.deg_p), std::max(deg_q, builtin.deg_q), options);
}

struct CompiledBranch {
  runtime::jit::EvaluatorFn fn = nullptr;
  runtime::jit::EvaluatorFn jacobian = nullptr;  ///< <symbol>_jacobian, nullptr when not emitted
  std::shared_ptr<runtime::jit::CompiledLibrary> library;
};

// Emits, compiles and loads one branch evaluator. `spec_text` is what the code depends on; its
// hash names the symbols (`stem` + hash), so several loaded libraries stay apart.
CompiledBranch compile_branch(const EvaluatorFunction& fn, const std::string& spec_path,
                              const std::string& spec_text, const std::string& stem,
                              const ModelCompilerOptions& options, const std::string& what) {
  EmitOptions opts;
  opts.spec_path = spec_path;
  opts.spec_text = spec_text;
  opts.regenerate_command = "(compiled on demand by hisnet; not checked in)";
  const std::string tag = spec_hash(spec_text, kGeneratorVersion);
  const std::string suffix = tag.substr(tag.find(':') + 1);
  opts.symbol_prefix = "hisnet_" + stem + suffix + "_";
  opts.cpp_namespace = "hisnet::generated::" + stem + suffix;
  const auto lib = compile(emit_source(opts, {fn}), opts.symbol_prefix, options, what);
  return {function(lib, opts.symbol_prefix + fn.name),
          fn.jacobian ? function(lib, opts.symbol_prefix + fn.name + "_jacobian") : nullptr,
          std::make_shared<runtime::jit::CompiledLibrary>(lib)};
}

// The netlist with its numeric values dropped: the generated code depends only on this (values
// are inputs), so editing a value in the file reuses the compiled evaluator.
std::string netlist_structure_text(const Netlist& netlist) {
  Netlist structure;
  for (NetlistElement e : netlist.elements()) {
    e.value.reset();
    structure.add_element(std::move(e));
  }
  for (const auto& p : netlist.ports()) structure.add_port(p);
  return structure.to_text();
}

}  // namespace

runtime::NetworkModel model_for_network(const SpNetwork& network, const std::string& id,
                                        const ModelCompilerOptions& options) {
  if (!options.force_compile) {
    for (auto& m : runtime::NetworkModel::builtin()) {
      if (m.id() != "benchmark" && m.expr() == network.to_string()) return m;
    }
  }
  // Degrees of this network's branch operator decide which host serves it.
  symbolic::SymbolTable t;
  const auto g = symbolic::candidate_branch(symbolic::sp_impedance(network, t), t);
  const runtime::HostModel host = host_serving(g.P.degree(), g.Q.degree(), options);
  const EvaluatorFunction fn = branch_function("branch", network, host.deg_p, host.deg_q);
  const CompiledBranch b = compile_branch(fn, "specs/generated.json", network.to_string(), "n",
                                          options, "network " + network.to_string());
  return runtime::NetworkModel(id, network.to_string(), fn.input_names, b.fn, host, b.library,
                               b.jacobian);
}

runtime::NetworkModel model_for_netlist(const Netlist& netlist, const std::string& id,
                                        const ModelCompilerOptions& options) {
  symbolic::SymbolTable t;
  const auto g = netlist_branch_operator(netlist, t);
  const runtime::HostModel host = host_serving(g.P.degree(), g.Q.degree(), options);
  const EvaluatorFunction fn = netlist_branch_function("branch", netlist, host.deg_p, host.deg_q);
  const std::string structure = netlist_structure_text(netlist);
  const CompiledBranch b =
      compile_branch(fn, "branch.net", structure, "net", options, "netlist " + netlist.source());
  runtime::NetworkModel model(id, "netlist " + netlist.source(), fn.input_names, b.fn, host,
                              b.library, b.jacobian);
  model.set_signature("netlist\n" + structure);
  const auto bound = netlist.bound_values();
  model.set_element_defaults(std::map<std::string, double>(bound.begin(), bound.end()));
  return model;
}

runtime::NetworkModel model_for_text(const std::string& text, const ModelCompilerOptions& options) {
  if (text == "benchmark" || text == "R") return runtime::NetworkModel::find_builtin("benchmark");
  for (auto& m : runtime::NetworkModel::builtin()) {
    if (m.id() == text) return m;
  }
  const SpNetwork n = parse_sp_network(text, "--network");
  return model_for_network(n, n.to_string(), options);
}

}  // namespace hisnet::codegen
