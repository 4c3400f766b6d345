#include "cli/model_provider.h"

#include <memory>

#include "cli/host_placement.h"
#include "codegen/models/batch_compile.h"
#include "codegen/models/compiled_models.h"
#include "codegen/models/port_model.h"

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

namespace {

codegen::PortModelOptions port_options(const HostPlacement& placement, const std::string& id) {
  codegen::PortModelOptions o;
  o.placement.mirror = placement.mirror;
  o.placement.one_set = placement.one_set;
  o.id = id;
  return o;
}

runtime::NetworkModel as_network_model(runtime::PortNetworkModel m) {
  return runtime::NetworkModel::from_ports(
      std::make_shared<const runtime::PortNetworkModel>(std::move(m)));
}

}  // namespace

runtime::NetworkModel port_network_model(const HostPlacement& placement, const SpNetwork* candidate,
                                         const std::string& id) {
  const Netlist host = read_host(placement);
  const auto o = port_options(placement, id);
  if (candidate == nullptr) return as_network_model(codegen::port_model(host, o));
  return as_network_model(codegen::port_model(host, placement.sites(), *candidate, o));
}

runtime::NetworkModel port_network_model(const HostPlacement& placement, const Netlist& candidate,
                                         const std::string& id) {
  return as_network_model(codegen::port_model(read_host(placement), placement.sites(), candidate,
                                              port_options(placement, id)));
}

}  // namespace hisnet::cli
