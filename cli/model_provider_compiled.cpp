#include "cli/model_provider.h"

#include "codegen/models/batch_compile.h"
#include "codegen/models/compiled_models.h"

namespace hisnet::cli {

namespace {
const codegen::CompiledModels& compiled_models() {
  static const codegen::CompiledModels provider;
  return provider;
}
}  // namespace

const runtime::ModelProvider& model_provider() { return compiled_models(); }

std::size_t count_models_to_compile(const std::vector<SpNetwork>& networks) {
  std::size_t n = 0;
  for (const SpNetwork& net : networks) n += compiled_models().needs_compile(net) ? 1 : 0;
  return n;
}

PrecompileSummary precompile_models(
    const std::vector<SpNetwork>& networks, std::size_t per_library, int threads,
    const std::function<void(std::size_t done, std::size_t total)>& progress) {
  codegen::BatchCompileOptions options;
  if (per_library > 0) options.per_library = per_library;
  options.threads = threads;
  options.progress = progress;
  const codegen::BatchCompileSummary b =
      codegen::compile_in_batches(networks, compiled_models(), options);
  return {b.networks, b.not_needed, b.compiled, b.libraries, b.derive_seconds, b.compile_seconds};
}

bool can_compile_models() { return true; }

}  // namespace hisnet::cli
