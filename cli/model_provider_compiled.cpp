#include "cli/model_provider.h"

#include <memory>

#include "cli/host_placement.h"
#include "codegen/models/compiled_models.h"
#include "codegen/models/port_model.h"

namespace hisnet::cli {

const runtime::ModelProvider& model_provider() {
  static const codegen::CompiledModels provider;
  return provider;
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
