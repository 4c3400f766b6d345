#include "cli/model_provider.h"

#include "codegen/models/compiled_models.h"

namespace hisnet::cli {

const runtime::ModelProvider& model_provider() {
  static const codegen::CompiledModels provider;
  return provider;
}

bool can_compile_models() { return true; }

}  // namespace hisnet::cli
