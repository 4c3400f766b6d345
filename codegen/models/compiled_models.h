#pragma once
/// \file
/// Models compiled on demand, as a runtime::ModelProvider (runtime/models/model_provider.h). For
/// a network it asks, in this order and stopping at the first answer:
///   1. the fallback provider (the built-ins of generated/, matched by structure), unless
///      compiling is forced;
///   2. the on-disk cache by structure (codegen/models/model_cache.h): the evaluator source
///      emitted by an earlier run, loaded through runtime/jit's content-hash cache; no GiNaC;
///   3. GiNaC: the branch operator is derived once, its degrees choose the host (the checked-in
///      one when large enough, else one of the needed degrees, itself cached by structure), the
///      evaluator is emitted, compiled with the system C++ compiler, loaded and recorded.
/// One host serves every candidate, so a new candidate costs one small compile; a cache hit
/// costs a file read and a dlopen.

#include <string>

#include "codegen/models/model_cache.h"
#include "runtime/jit/compiled_library.h"
#include "runtime/models/builtin_models.h"
#include "runtime/models/model_provider.h"

namespace hisnet::codegen {

struct ModelCompilerOptions {
  runtime::jit::JitOptions jit;
  /// Never use the checked-in evaluators (tests and benchmarks of the compile path).
  bool force_compile = false;
};

/// A branch evaluator emitted but not compiled yet (batch_compile.h compiles many in one
/// library): its cache key (runtime::structure_key), a description for messages, its
/// self-contained source (every symbol under record.symbol_prefix, so sources concatenate) and
/// the record the cache by structure gets once it is compiled.
struct PendingBranch {
  std::string key;
  std::string what;
  std::string source;
  CachedEvaluator record;
};

class CompiledModels : public runtime::ModelProvider {
 public:
  /// `fallback` (default: runtime::BuiltinModels::instance()) must outlive this provider.
  explicit CompiledModels(ModelCompilerOptions options = {},
                          const runtime::ModelProvider* fallback = nullptr);

  /// The model of `network` (id: `id` unless the fallback has it under its own id). Throws
  /// hisnet::Error with the compiler's message when compiling fails.
  std::optional<runtime::NetworkModel> find(const SpNetwork& network,
                                            const std::string& id) const override;
  /// The model of a one-port netlist (any topology, bridges included): Z_N = Z_11 by nodal
  /// analysis; expr() "netlist <source>", signature() its structure_key, the values written in
  /// the netlist its element defaults. Throws the errors of netlist_branch_impedance, or
  /// hisnet::Error when compiling fails.
  std::optional<runtime::NetworkModel> find(const Netlist& netlist,
                                            const std::string& id) const override;

  /// The branch of `network` derived and emitted but not compiled, or std::nullopt when it
  /// needs no compiling: the fallback has it (unless compiling is forced) or the cache by
  /// structure holds it already. A host it needs is loaded (compiled when not cached).
  std::optional<PendingBranch> pending(const SpNetwork& network) const;
  /// Whether find(network) would compile: neither the fallback (unless compiling is forced) nor
  /// the cache by structure has it. No GiNaC, no compiler.
  bool needs_compile(const SpNetwork& network) const;

  const ModelCompilerOptions& options() const noexcept { return options_; }

 private:
  ModelCompilerOptions options_;
  const runtime::ModelProvider& fallback_;
};

/// Source of a host evaluator for the given branch degrees (the host's extern "C" symbols are
/// hisnet_host_p<P>q<Q>_tf and _layout).
std::string host_source(int deg_p, int deg_q);

}  // namespace hisnet::codegen
