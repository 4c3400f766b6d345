#include "codegen/models/compiled_models.h"

#include <algorithm>
#include <functional>
#include <map>
#include <mutex>

#include "codegen/emitter.h"
#include "codegen/models/library_loading.h"
#include "codegen/models/model_cache.h"
#include "codegen/models/model_generator.h"
#include "codegen/models/netlist_branch.h"
#include "codegen/spec_hash.h"
#include "codegen/version.h"
#include "network/errors.h"

namespace hisnet::codegen {

namespace {

constexpr const char* kOnDemand = "(compiled on demand by hisnet; not checked in)";

// The host of these degrees from the cache by structure, else derived, compiled and recorded.
runtime::HostModel load_or_build_host(int deg_p, int deg_q, const ModelCompilerOptions& options) {
  const std::string name = "host_p" + std::to_string(deg_p) + "q" + std::to_string(deg_q);
  const std::string key = "host\n" + name;
  CachedEvaluator record;
  runtime::jit::CompiledLibrary lib = [&] {
    if (auto hit = find_cached_evaluator(options.jit, key)) {
      record = std::move(*hit);
      return compile_evaluators(record.source, record.symbol_prefix, options.jit,
                                "the evaluator of the half-car host " + name);
    }
    record.symbol_prefix = "hisnet_" + name + "_";
    record.deg_p = deg_p;
    record.deg_q = deg_q;
    auto built = compile_evaluators(host_source(deg_p, deg_q), record.symbol_prefix, options.jit,
                                    "the evaluator of the half-car host " + name);
    record_cached_evaluator(options.jit, key, record, built);
    return built;
  }();
  runtime::HostModel host;
  host.name = name;
  host.tf = exported_function(lib, record.symbol_prefix + "tf");
  double layout[3];
  exported_function(lib, record.symbol_prefix + "layout")(nullptr, layout);
  host.deg_p = deg_p;
  host.deg_q = deg_q;
  host.deg_den = static_cast<int>(layout[2]);
  host.keep_alive = std::make_shared<runtime::jit::CompiledLibrary>(lib);
  return host;
}

// Hosts loaded in this process, by degrees (the disk cache makes later processes cheap too).
runtime::HostModel host_for(int deg_p, int deg_q, const ModelCompilerOptions& options) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, runtime::HostModel> hosts;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = hosts.find({deg_p, deg_q});
  if (it != hosts.end()) return it->second;
  return hosts.emplace(std::make_pair(deg_p, deg_q), load_or_build_host(deg_p, deg_q, options))
      .first->second;
}

// The host that serves a branch operator of these degrees: the checked-in one when it is large
// enough (and compiling is not forced), else one of the needed degrees compiled on demand.
runtime::HostModel host_serving(int deg_p, int deg_q, const ModelCompilerOptions& options) {
  const runtime::HostModel& builtin = runtime::BuiltinModels::instance().host();
  if (!options.force_compile && deg_p <= builtin.deg_p && deg_q <= builtin.deg_q) return builtin;
  return host_for(std::max(deg_p, builtin.deg_p), std::max(deg_q, builtin.deg_q), options);
}

struct CompiledBranch {
  std::vector<std::string> inputs;  ///< the model's parameters
  runtime::HostModel host;
  runtime::jit::EvaluatorFn fn = nullptr;
  runtime::jit::EvaluatorFn jacobian = nullptr;  ///< <symbol>_jacobian, nullptr when not emitted
  std::shared_ptr<runtime::jit::CompiledLibrary> library;
};

CompiledBranch loaded_branch(const CachedEvaluator& record, runtime::HostModel host,
                             const runtime::jit::CompiledLibrary& lib) {
  const std::string symbol = record.symbol_prefix + "branch";
  return {record.inputs, std::move(host), exported_function(lib, symbol),
          record.has_jacobian ? exported_function(lib, symbol + "_jacobian") : nullptr,
          std::make_shared<runtime::jit::CompiledLibrary>(lib)};
}

// How to derive a branch when the cache by structure has none (the GiNaC work), and what its
// code depends on: `spec_text`, whose hash names the symbols (`stem` + hash), so that several
// loaded libraries stay apart.
struct BranchRecipe {
  std::string key;  ///< runtime::structure_key of the network or netlist
  std::string what;
  std::string spec_path, spec_text, stem;
  std::function<BranchDerivation()> derive;
};

// The branch's evaluator source and its record, derived (GiNaC) and emitted, not compiled.
PendingBranch emit_branch(const BranchRecipe& r, const ModelCompilerOptions& options) {
  const BranchDerivation d = r.derive();  // the one derivation of this model
  runtime::HostModel host = host_serving(d.g.P.degree(), d.g.Q.degree(), options);
  const EvaluatorFunction fn =
      branch_function("branch", d, host.deg_p, host.deg_q, JacobianSpec::all(), r.what);
  EmitOptions opts;
  opts.spec_path = r.spec_path;
  opts.spec_text = r.spec_text;
  opts.regenerate_command = kOnDemand;
  const std::string tag = spec_hash(r.spec_text, kGeneratorVersion);
  const std::string suffix = tag.substr(tag.find(':') + 1);
  opts.symbol_prefix = "hisnet_" + r.stem + suffix + "_";
  opts.cpp_namespace = "hisnet::generated::" + r.stem + suffix;
  const CachedEvaluator record{"",         opts.symbol_prefix, fn.input_names,
                               host.deg_p, host.deg_q,         fn.jacobian.has_value()};
  return {r.key, r.what, emit_source(opts, {fn}), record};
}

CompiledBranch cached_or_compiled_branch(const BranchRecipe& r,
                                         const ModelCompilerOptions& options) {
  if (auto hit = find_cached_evaluator(options.jit, r.key)) {
    runtime::HostModel host = host_serving(hit->deg_p, hit->deg_q, options);
    return loaded_branch(*hit, std::move(host),
                         compile_evaluators(hit->source, hit->symbol_prefix, options.jit,
                                            "the evaluator of " + r.what));
  }
  const PendingBranch p = emit_branch(r, options);
  const auto lib = compile_evaluators(p.source, p.record.symbol_prefix, options.jit,
                                      "the evaluator of " + r.what);
  record_cached_evaluator(options.jit, r.key, p.record, lib);
  return loaded_branch(p.record, host_serving(p.record.deg_p, p.record.deg_q, options), lib);
}

BranchRecipe network_recipe(const SpNetwork& network) {
  const std::string text = network.to_string();
  return {runtime::structure_key(network),
          "network " + text,
          "specs/generated.json",
          text,
          "n",
          [network] { return derive_branch(network); }};
}

}  // namespace

std::string host_source(int deg_p, int deg_q) {
  EmitOptions opts;
  const std::string name = "host_p" + std::to_string(deg_p) + "q" + std::to_string(deg_q);
  opts.spec_path = "specs/generated.json";
  opts.spec_text = "on-demand host " + name;
  opts.regenerate_command = kOnDemand;
  opts.symbol_prefix = "hisnet_" + name + "_";
  opts.cpp_namespace = "hisnet::generated::" + name;
  return emit_source(opts, host_functions("tf", deg_p, deg_q));
}

CompiledModels::CompiledModels(ModelCompilerOptions options, const runtime::ModelProvider* fallback)
    : options_(std::move(options)),
      fallback_(fallback ? *fallback : runtime::BuiltinModels::instance()) {}

std::optional<runtime::NetworkModel> CompiledModels::find(const SpNetwork& network,
                                                          const std::string& id) const {
  if (!options_.force_compile) {
    if (auto m = fallback_.find(network, id)) return m;
  }
  const CompiledBranch b = cached_or_compiled_branch(network_recipe(network), options_);
  return runtime::NetworkModel(id, network.to_string(), b.inputs, b.fn, b.host, b.library,
                               b.jacobian);
}

bool CompiledModels::needs_compile(const SpNetwork& network) const {
  if (!options_.force_compile && fallback_.find(network, "needs_compile")) return false;
  return !find_cached_evaluator(options_.jit, runtime::structure_key(network));
}

std::optional<PendingBranch> CompiledModels::pending(const SpNetwork& network) const {
  if (!options_.force_compile && fallback_.find(network, "pending")) return std::nullopt;
  const BranchRecipe r = network_recipe(network);
  if (find_cached_evaluator(options_.jit, r.key)) return std::nullopt;
  return emit_branch(r, options_);
}

std::optional<runtime::NetworkModel> CompiledModels::find(const Netlist& netlist,
                                                          const std::string& id) const {
  if (!options_.force_compile) {
    if (auto m = fallback_.find(netlist, id)) return m;
  }
  const std::string key = runtime::structure_key(netlist);
  // The symbols' names hash the structure text alone (as they always have).
  const std::string structure = key.substr(key.find('\n') + 1);
  const CompiledBranch b =
      cached_or_compiled_branch({key, "netlist " + netlist.source(), "branch.net", structure, "net",
                                 [&] { return derive_netlist_branch(netlist); }},
                                options_);
  runtime::NetworkModel model(id, "netlist " + netlist.source(), b.inputs, b.fn, b.host, b.library,
                              b.jacobian);
  model.set_signature(key);
  const auto bound = netlist.bound_values();
  model.set_element_defaults(std::map<std::string, double>(bound.begin(), bound.end()));
  return model;
}

}  // namespace hisnet::codegen
