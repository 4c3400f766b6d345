#include "cli/model_provider.h"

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

}  // namespace hisnet::cli
