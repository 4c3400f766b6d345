#include "cli/realise_request.h"

#include "cli/network_model_argument.h"
#include "network/errors.h"
#include "runtime/errors.h"
#include "runtime/models/network_model.h"
#include "study/design_study.h"

namespace hisnet::cli {

void RealiseRequest::resolve() {
  builtin = false;
  try {
    const runtime::NetworkModel m = runtime::NetworkModel::find_builtin(candidate);
    network = m.id() == "benchmark" ? "R" : m.expr();
    builtin = true;
  } catch (const runtime::OptionError&) {
    check_builtin_id(candidate, "CANDIDATE");
    network = parse_sp_network(candidate, "CANDIDATE").to_string();
  }
}

bool RealiseRequest::needs_linear_start() const {
  for (const auto& name : parse_sp_network(network, "CANDIDATE").element_names())
    if (!values.count(name)) return true;
  return false;
}

void RealiseRequest::validate() const {
  names.check([&] { options.validate(); });
  settings.vehicle.validate();
  params.validate();
  // The linear optimisation is a design study of this one network (study/linear_start.h); its
  // budget is checked even when --values makes it unneeded (a bad one is a mistake either way).
  names.check(
      [&] {
        study::DesignOptions linear;
        linear.budget = linear_budget;
        linear.validate();
      },
      "linear.");
  const SpNetwork net = parse_sp_network(network, "CANDIDATE");
  if (!needs_linear_start()) return;
  if (!values.empty()) {
    std::string all;
    for (const auto& n : net.element_names()) all += (all.empty() ? "" : ", ") + n;
    throw ValueError("--values gives some but not all element values of '" + network +
                     "'; give every element (" + all +
                     ") and optionally C_A, or none to start from a linear optimisation");
  }
}

}  // namespace hisnet::cli
