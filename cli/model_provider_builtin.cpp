#include "cli/model_provider.h"

#include "cli/host_placement.h"
#include "network/errors.h"
#include "runtime/models/builtin_models.h"

namespace hisnet::cli {

namespace {

// The built-ins, with an error that names the build option a user needs.
class BuiltinOnly final : public runtime::BuiltinModels {
 protected:
  std::string unavailable_message(const std::string& what) const override {
    return "this build has no symbolic layer (HISNET_BUILD_SYMBOLIC=OFF): " +
           BuiltinModels::unavailable_message(what) +
           "; rebuild with -DHISNET_BUILD_SYMBOLIC=ON (needs GiNaC) to compile it on demand";
  }
};

}  // namespace

const runtime::ModelProvider& model_provider() {
  static const BuiltinOnly provider{};
  return provider;
}

bool can_compile_models() { return false; }

namespace {

[[noreturn]] void no_port_models() {
  throw ValueError(
      "this build has no symbolic layer (HISNET_BUILD_SYMBOLIC=OFF): a candidate at another "
      "location than the accumulator inlet, or a host of your own (--host), needs its pipelines' "
      "port operators derived and compiled; rebuild with -DHISNET_BUILD_SYMBOLIC=ON (needs GiNaC)");
}

}  // namespace

runtime::NetworkModel port_network_model(const HostPlacement&, const SpNetwork*,
                                         const std::string&) {
  no_port_models();
}

runtime::NetworkModel port_network_model(const HostPlacement&, const Netlist&, const std::string&) {
  no_port_models();
}

std::size_t count_models_to_compile(const std::vector<SpNetwork>&) { return 0; }

PrecompileSummary precompile_models(const std::vector<SpNetwork>& networks, std::size_t, int,
                                    const std::function<void(std::size_t, std::size_t)>&) {
  PrecompileSummary s;
  s.networks = s.not_needed = networks.size();
  return s;
}

}  // namespace hisnet::cli
