#include "runtime/models/model_provider.h"

#include "runtime/models/builtin_models.h"

namespace hisnet::runtime {

std::string structure_key(const SpNetwork& network) { return network.to_string(); }

std::string structure_key(const Netlist& netlist) {
  Netlist structure;
  for (NetlistElement e : netlist.elements()) {
    e.value.reset();
    structure.add_element(std::move(e));
  }
  for (const auto& p : netlist.ports()) structure.add_port(p);
  return "netlist\n" + structure.to_text();
}

NetworkModel ModelProvider::model(const SpNetwork& network, const std::string& id) const {
  if (auto m = find(network, id)) return std::move(*m);
  throw ModelUnavailableError(unavailable_message("network " + network.to_string()));
}

NetworkModel ModelProvider::model(const Netlist& netlist, const std::string& id) const {
  if (auto m = find(netlist, id)) return std::move(*m);
  throw ModelUnavailableError(unavailable_message("netlist " + netlist.source()));
}

std::string ModelProvider::unavailable_message(const std::string& what) const {
  return "no model for " + what;
}

NetworkModel model_for_text(const ModelProvider& provider, const std::string& text) {
  const BuiltinModels& builtins = BuiltinModels::instance();
  if (text == "benchmark" || text == "R") return builtins.benchmark();
  if (auto m = builtins.by_id(text)) return std::move(*m);
  const SpNetwork network = parse_sp_network(text, "--network");
  return provider.model(network, network.to_string());
}

}  // namespace hisnet::runtime
