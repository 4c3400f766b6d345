#pragma once
/// \file
/// Compiling an emitted evaluator source and taking its exported functions, for every model
/// kind that codegen/models builds on demand (branch and host evaluators, pipeline evaluators).
/// A failure here is hisnet's, not the user's: the source is generated, so both throw
/// InternalError.

#include <string>

#include "runtime/jit/compiled_library.h"

namespace hisnet::codegen {

/// `source` compiled and loaded through the JIT cache of `jit` with `prefix` as its symbol
/// prefix. InternalError "cannot compile <what>: <compiler message>".
runtime::jit::CompiledLibrary compile_evaluators(const std::string& source,
                                                 const std::string& prefix,
                                                 runtime::jit::JitOptions jit,
                                                 const std::string& what);

/// The evaluator `symbol` exported by `library`; InternalError naming the symbol when absent.
runtime::jit::EvaluatorFn exported_function(const runtime::jit::CompiledLibrary& library,
                                            const std::string& symbol);

}  // namespace hisnet::codegen
