#include "runtime/models/builtin_models.h"

#include "generated/catalogue.h"
#include "runtime/errors.h"

namespace hisnet::runtime {

namespace {

HostModel checked_in_host() {
  const auto& h = generated::host();
  double layout[3];
  h.layout(nullptr, layout);
  return {h.name, h.tf, h.deg_p, h.deg_q, static_cast<int>(layout[2]), nullptr};
}

NetworkModel model_of(const generated::BranchEntry& b, const std::string& id,
                      const HostModel& host) {
  return NetworkModel(id, b.expr, b.parameters, b.fn, host, nullptr, b.jacobian);
}

const generated::BranchEntry& benchmark_entry() {
  // The benchmark is the network R (the accumulator-inlet resistance itself), found by structure.
  const std::string key = structure_key(parse_sp_network("R"));
  for (const auto& b : generated::branches()) {
    if (structure_key(parse_sp_network(b.expr)) == key) return b;
  }
  throw ModelError("generated/ has no evaluator of the network R (the benchmark)");
}

NetworkModel benchmark_model(const HostModel& host) {
  NetworkModel m = model_of(benchmark_entry(), "benchmark", host);
  m.set_vehicle_defaults({{"R", "R_a"}});
  return m;
}

}  // namespace

const BuiltinModels& BuiltinModels::instance() {
  static const BuiltinModels models;
  return models;
}

BuiltinModels::BuiltinModels() : host_(checked_in_host()), benchmark_(benchmark_model(host_)) {
  for (const auto& b : generated::branches()) {
    by_structure_.emplace(structure_key(parse_sp_network(b.expr)), candidates_.size());
    candidates_.push_back(model_of(b, b.id, host_));
  }
}

std::vector<NetworkModel> BuiltinModels::all() const {
  std::vector<NetworkModel> out{benchmark_};
  out.insert(out.end(), candidates_.begin(), candidates_.end());
  return out;
}

std::optional<NetworkModel> BuiltinModels::by_id(const std::string& id) const {
  if (id == benchmark_.id()) return benchmark_;
  for (const auto& m : candidates_) {
    if (m.id() == id) return m;
  }
  return std::nullopt;
}

std::optional<NetworkModel> BuiltinModels::find(const SpNetwork& network,
                                                const std::string& /*id*/) const {
  const auto it = by_structure_.find(structure_key(network));
  if (it == by_structure_.end()) return std::nullopt;
  return candidates_[it->second];
}

std::optional<NetworkModel> BuiltinModels::find(const Netlist& /*netlist*/,
                                                const std::string& /*id*/) const {
  return std::nullopt;
}

std::string BuiltinModels::unavailable_message(const std::string& what) const {
  std::string list;
  for (const auto& m : candidates_) list += (list.empty() ? "" : ", ") + m.id();
  return what + " is not built in (generated/ has the benchmark and " + list + ")";
}

}  // namespace hisnet::runtime
