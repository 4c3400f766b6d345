#include "codegen/models/model_compiler.h"

namespace hisnet::codegen {

runtime::NetworkModel model_for_network(const SpNetwork& network, const std::string& id,
                                        const ModelCompilerOptions& options) {
  return CompiledModels(options).model(network, id);
}

runtime::NetworkModel model_for_netlist(const Netlist& netlist, const std::string& id,
                                        const ModelCompilerOptions& options) {
  return CompiledModels(options).model(netlist, id);
}

runtime::NetworkModel model_for_text(const std::string& text, const ModelCompilerOptions& options) {
  return runtime::model_for_text(CompiledModels(options), text);
}

}  // namespace hisnet::codegen
