#pragma once
/// \file
/// The model provider of this build of the hisnet program (runtime/models/model_provider.h):
/// with the symbolic layer, codegen::CompiledModels (built-ins, then the on-disk cache by
/// structure, then compiled on demand); without it (HISNET_BUILD_SYMBOLIC=OFF), the built-ins
/// alone, whose error for any other network says how to get a build that compiles it. CMake
/// picks the implementation (model_provider_compiled.cpp or model_provider_builtin.cpp).

#include "runtime/models/model_provider.h"

namespace hisnet::cli {

/// The process-wide provider (thread-safe).
const runtime::ModelProvider& model_provider();

/// Whether this build can compile models of new networks (it has the symbolic layer).
bool can_compile_models();

}  // namespace hisnet::cli
