#pragma once
/// \file
/// Many models compiled in a few shared libraries (`hisnet compile`, and `hisnet design` before
/// a sweep): every network that is neither a built-in nor in the cache by structure is derived
/// and emitted (CompiledModels::pending), the sources are concatenated `per_library` at a time
/// into one translation unit each, each is compiled once through runtime/jit (content-hash
/// cache, per-key lock, verified before dlopen) and every network is recorded in the cache by
/// structure (model_cache.h) with the batch source. A later CompiledModels::find of any of them
/// is then a cache hit on the batch library: no GiNaC, no compiler. docs/DESIGN.md, "Batch
/// compile", has the measurements behind the default.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "codegen/models/compiled_models.h"
#include "network/sp_network.h"

namespace hisnet::codegen {

/// Networks per library by default: one compiler run costs ~0.3 s of start-up and headers,
/// then time linear in the code, so large batches save the start-up without long single runs.
inline constexpr std::size_t kDefaultNetworksPerLibrary = 64;

struct BatchCompileOptions {
  std::size_t per_library = kDefaultNetworksPerLibrary;  ///< >= 1
  int threads = 1;  ///< compiler runs at once (batches are independent); <= 0: every core
  /// Called before the first batch (0 done) and after each batch is compiled: networks
  /// compiled so far, of how many. Not called when nothing needs compiling.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct BatchCompileSummary {
  std::size_t networks = 0;      ///< asked for
  std::size_t not_needed = 0;    ///< built-in or already in the cache by structure
  std::size_t compiled = 0;      ///< compiled here
  std::size_t libraries = 0;     ///< batch libraries built (or found in the jit cache)
  double derive_seconds = 0.0;   ///< GiNaC derivation and emission
  double compile_seconds = 0.0;  ///< wall time of the compiler runs (with `threads` at once)
  std::vector<std::string> library_paths;
};

/// Compiles the models of `networks` that need compiling, in batches. When a batch does not
/// compile or lacks a symbol, the other batches are still compiled (and recorded), then the
/// first failure is thrown as InternalError with the compiler's message.
BatchCompileSummary compile_in_batches(const std::vector<SpNetwork>& networks,
                                       const CompiledModels& models,
                                       const BatchCompileOptions& options = {});

/// The source of one batch library: the given self-contained sources, one after the other.
std::string batch_source(const std::vector<const PendingBranch*>& members);

}  // namespace hisnet::codegen
