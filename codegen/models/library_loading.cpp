#include "codegen/models/library_loading.h"

#include "network/errors.h"

namespace hisnet::codegen {

runtime::jit::CompiledLibrary compile_evaluators(const std::string& source,
                                                 const std::string& prefix,
                                                 runtime::jit::JitOptions jit,
                                                 const std::string& what) {
  jit.symbol_prefix = prefix;
  auto library = runtime::jit::compile_and_load(source, jit);
  if (!library.ok()) throw InternalError("cannot compile " + what + ": " + library.message());
  return library.value();
}

runtime::jit::EvaluatorFn exported_function(const runtime::jit::CompiledLibrary& library,
                                            const std::string& symbol) {
  auto f = library.function(symbol);
  if (!f.ok()) throw InternalError("compiled library lacks " + symbol + ": " + f.message());
  return f.value();
}

}  // namespace hisnet::codegen
