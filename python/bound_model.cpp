#include "python/bound_model.h"

#include <CLI/CLI.hpp>
#include <cmath>

#include "cli/network_input.h"
#include "cli/strict_numbers.h"
#include "network/errors.h"
#include "python/command_runner.h"
#include "runtime/numerics/number_format.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::python {

namespace {

// The options of Model() or Model.simulate(), with the keyword errors named for Python.
void parse_options(CLI::App& app, const std::string& name,
                   const std::vector<std::string>& options) {
  try {
    parse_arguments(app, name, options);
  } catch (const CLI::Success&) {
    throw ValueError(name +
                     ": help is not a keyword here; docs/PYTHON.md lists the keywords "
                     "(hisnet.run(['simulate', '--help']) prints the command's options)");
  } catch (const CLI::ExtrasError& e) {
    throw ValueError(name + ": " + e.what() +
                     " (the keywords are the command's options, '_' for '-': bump_height=0.05 "
                     "is --bump-height 0.05; docs/PYTHON.md)");
  }
}

}  // namespace

BoundModel::Options BoundModel::parse(const std::vector<std::string>& options) {
  Options o;
  CLI::App app{"hisnet.Model", "Model"};
  cli::add_model_options(app, o.network, o.set, o.vehicle);
  cli::add_host_placement_options(app, o.placement);
  cli::harden_numeric_options(app);
  parse_options(app, "Model", options);
  return o;
}

BoundModel::BoundModel(const std::vector<std::string>& options) : BoundModel(parse(options)) {}

BoundModel::BoundModel(const Options& o)
    : network_(cli::model_for_placement(o.network, o.placement)),
      settings_(cli::read_model_settings(o.vehicle, o.set)) {
  if (network_.netlist) cli::check_netlist_values(*network_.netlist, settings_.element_values);
  bound_ = network_.model.bind(settings_.vehicle, settings_.element_values);
  if (!network_.model.is_port_model()) {
    transfer_ = network_.model.transfer_matrix(settings_.vehicle, bound_);
  }
}

std::vector<std::pair<std::string, double>> BoundModel::values() const {
  std::vector<std::pair<std::string, double>> out;
  const auto& names = network_.model.parameters();
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], bound_[i]);
  return out;
}

std::complex<double> BoundModel::tf(std::complex<double> s, int output, int input) const {
  const std::complex<double> v =
      transfer_ ? transfer_->evaluate(output, input, s)
                : network_.model.frequency_response(settings_.vehicle, bound_, s)(output, input);
  if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
    throw SingularNetworkError("s = " + cli::format_complex(s) + " is a pole of " +
                               std::string(runtime::half_car::kOutputNames[output]) + "/" +
                               std::string(runtime::half_car::kInputNames[input]) + " of " +
                               network_.model.expr());
  }
  return v;
}

void BoundModel::tf(const std::complex<double>* s, std::complex<double>* out, std::size_t n,
                    int output, int input) const {
  for (std::size_t k = 0; k < n; ++k) out[k] = tf(s[k], output, input);
}

runtime::StateSpace BoundModel::state_space() const {
  return network_.model.state_space(settings_.vehicle, bound_);
}

std::shared_ptr<cli::SimulationRun> BoundModel::simulate(
    const std::vector<std::string>& case_options) const {
  cli::SimulationCase c;
  CLI::App app{"hisnet.Model.simulate", "simulate"};
  cli::add_simulation_case_options(&app, c);
  cli::harden_numeric_options(app);
  parse_options(app, "simulate", case_options);
  const cli::CheckedSimulationCase checked = cli::check_simulation_case(c);
  return std::make_shared<cli::SimulationRun>(
      cli::simulate_case(c, checked, network_.model, settings_.vehicle, bound_));
}

}  // namespace hisnet::python
