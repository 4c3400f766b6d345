#pragma once
/// \file
/// The model provider of this build of the hisnet program (runtime/models/model_provider.h):
/// with the symbolic layer, codegen::CompiledModels (built-ins, then the on-disk cache by
/// structure, then compiled on demand); without it (HISNET_BUILD_SYMBOLIC=OFF), the built-ins
/// alone, whose error for any other network says how to get a build that compiles it. CMake
/// picks the implementation (model_provider_compiled.cpp or model_provider_builtin.cpp).

#include <cstddef>
#include <functional>
#include <vector>

#include "network/sp_network.h"
#include "runtime/models/model_provider.h"

namespace hisnet::cli {

/// The process-wide provider (thread-safe).
const runtime::ModelProvider& model_provider();

/// Whether this build can compile models of new networks (it has the symbolic layer).
bool can_compile_models();

/// How many of `networks` model_provider() would compile (neither built in nor cached); 0 in a
/// build without the symbolic layer (it compiles nothing).
std::size_t count_models_to_compile(const std::vector<SpNetwork>& networks);

/// What precompile_models did.
struct PrecompileSummary {
  std::size_t networks = 0;    ///< asked for
  std::size_t not_needed = 0;  ///< built-in, or already in the cache by structure
  std::size_t compiled = 0;    ///< compiled now
  std::size_t libraries = 0;   ///< batch libraries they went into
  double derive_seconds = 0.0, compile_seconds = 0.0;
};

/// Compiles the models of `networks` that model_provider() does not have yet in batch
/// libraries of `per_library` networks (codegen/models/batch_compile.h; 0: the default), so
/// that model_provider().model() of each is a cache hit. `progress` (may be empty) is told the
/// networks compiled so far. Does nothing in a build without the symbolic layer.
PrecompileSummary precompile_models(
    const std::vector<SpNetwork>& networks, std::size_t per_library = 0, int threads = 0,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace hisnet::cli
