#pragma once
/// \file
/// The one seam between the study and where models come from. A ModelProvider turns a network in
/// place of the accumulator-inlet resistance (a series-parallel network or a one-port netlist,
/// docs/MODEL.md §3.2) into a bound-ready runtime::NetworkModel. Two implementations:
///   - runtime::BuiltinModels (runtime/models/builtin_models.h): the checked-in evaluators of
///     generated/, matched by the network's structure; no GiNaC, no compiler.
///   - codegen::CompiledModels (codegen/models/compiled_models.h): the built-ins first, then the
///     on-disk cache by structure, then GiNaC + the system compiler (runtime/jit).
/// Callers (the CLI, the model compiler's convenience functions) hold a `const ModelProvider&`
/// and never look inside another layer's catalogue.

#include <optional>
#include <string>

#include "network/netlist.h"
#include "network/sp_network.h"
#include "runtime/errors.h"
#include "runtime/models/network_model.h"

namespace hisnet::runtime {

/// What a provider keys a model on: the canonical form of the network (SpNetwork is canonical,
/// so "(C | I) + R" and "R + (I | C)" have the same key) with its element names, which are the
/// model's parameters. Values never enter the key.
std::string structure_key(const SpNetwork& network);
/// The same for a one-port netlist: "netlist\n" then its canonical text without the values (the
/// generated code depends only on this, so editing a value reuses a compiled evaluator).
std::string structure_key(const Netlist& netlist);

class ModelProvider {
 public:
  virtual ~ModelProvider() = default;

  /// The model of `network`; `id` names it in reports when the provider makes a new one (a
  /// built-in keeps its own id, e.g. N12). std::nullopt when this provider has none.
  virtual std::optional<NetworkModel> find(const SpNetwork& network,
                                           const std::string& id) const = 0;
  /// The same for a one-port netlist (its values become the model's element defaults).
  virtual std::optional<NetworkModel> find(const Netlist& netlist, const std::string& id) const = 0;

  /// find(), or throws ModelUnavailableError with unavailable_message().
  NetworkModel model(const SpNetwork& network, const std::string& id) const;
  NetworkModel model(const Netlist& netlist, const std::string& id) const;

 protected:
  /// Why find() returned nothing for `what` ("network R + I", "netlist a.net").
  virtual std::string unavailable_message(const std::string& what) const;
};

/// No provider has a model for the network (a build without the symbolic layer asked for a
/// network that is not built in).
class ModelUnavailableError : public OptionError {
 public:
  using OptionError::OptionError;
};

/// The model for command-line text: "benchmark" or "R" (the benchmark: N1 with R = R_a), a
/// built-in id ("N12"), or any series-parallel expression (parsed, then `provider.model`, the
/// canonical text as its id). Throws the parser's ValueError or ModelUnavailableError.
NetworkModel model_for_text(const ModelProvider& provider, const std::string& text);

}  // namespace hisnet::runtime
