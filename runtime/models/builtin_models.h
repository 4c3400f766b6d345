#pragma once
/// \file
/// The built-in models: the checked-in evaluators of generated/ (the host of degrees 3/2 and
/// the candidates N1..N17 of R=1,I=1,C=1) as a ModelProvider. A network is matched by its
/// structure (structure_key: the canonical form, so any spelling of the same network matches),
/// never by the text a user typed. No GiNaC and no compiler: this is the whole model supply of a
/// build with HISNET_BUILD_SYMBOLIC=OFF.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/models/model_provider.h"

namespace hisnet::runtime {

class BuiltinModels : public ModelProvider {
 public:
  /// The catalogue of generated/ (built once per process).
  static const BuiltinModels& instance();

  /// Every candidate of generated/, in catalogue order (N1..N17).
  const std::vector<NetworkModel>& candidates() const { return candidates_; }
  /// The benchmark: the network R (N1's evaluator) with id "benchmark" whose element R defaults
  /// to the vehicle's R_a (NetworkModel::vehicle_defaults). Being the benchmark is this
  /// property of the model, not its id.
  const NetworkModel& benchmark() const { return benchmark_; }
  /// The benchmark then every candidate (the order NetworkModel::builtin() always had).
  std::vector<NetworkModel> all() const;
  /// A built-in by id ("benchmark", "N12"), or std::nullopt.
  std::optional<NetworkModel> by_id(const std::string& id) const;
  /// The checked-in host (degrees 3/2).
  const HostModel& host() const { return host_; }

  /// The built-in candidate with this structure (its own id; `id` is unused), or std::nullopt.
  std::optional<NetworkModel> find(const SpNetwork& network, const std::string& id) const override;
  /// A netlist is never built in (generated/ holds series-parallel candidates): std::nullopt.
  std::optional<NetworkModel> find(const Netlist& netlist, const std::string& id) const override;

 protected:
  BuiltinModels();
  std::string unavailable_message(const std::string& what) const override;

 private:
  HostModel host_;
  NetworkModel benchmark_;
  std::vector<NetworkModel> candidates_;
  std::map<std::string, std::size_t> by_structure_;  ///< structure_key -> candidates_ index
};

}  // namespace hisnet::runtime
