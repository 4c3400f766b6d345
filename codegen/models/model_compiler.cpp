#include "codegen/models/model_compiler.h"

#include <map>
#include <mutex>

#include "codegen/emitter.h"
#include "codegen/models/model_generator.h"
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
    throw Error("cannot compile the evaluator of " + what + ": " + lib.message());
  }
  return lib.value();
}

runtime::jit::EvaluatorFn function(const runtime::jit::CompiledLibrary& lib,
                                   const std::string& symbol) {
  auto f = lib.function(symbol);
  if (!f.ok()) throw Error("compiled library lacks " + symbol + ": " + f.message());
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
  const runtime::HostModel builtin = runtime::NetworkModel::builtin_host();
  runtime::HostModel host = builtin;
  if (options.force_compile || g.P.degree() > builtin.deg_p || g.Q.degree() > builtin.deg_q) {
    host = host_for(std::max(g.P.degree(), builtin.deg_p), std::max(g.Q.degree(), builtin.deg_q),
                    options);
  }
  const EvaluatorFunction fn = branch_function("branch", network, host.deg_p, host.deg_q);
  EmitOptions opts;
  opts.spec_path = "specs/generated.json";
  opts.spec_text = network.to_string();
  opts.regenerate_command = "(compiled on demand by hisnet; not checked in)";
  // A prefix per network keeps several loaded libraries apart.
  const std::string tag = spec_hash(network.to_string(), kGeneratorVersion);
  std::string suffix;
  for (char c : tag.substr(tag.find(':') + 1)) suffix += c;
  opts.symbol_prefix = "hisnet_n" + suffix + "_";
  opts.cpp_namespace = "hisnet::generated::n" + suffix;
  const auto lib = compile(emit_source(opts, {fn}), opts.symbol_prefix, options,
                           "network " + network.to_string());
  return runtime::NetworkModel(id, network.to_string(), fn.input_names,
                               function(lib, opts.symbol_prefix + "branch"), host,
                               std::make_shared<runtime::jit::CompiledLibrary>(lib));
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
