#pragma once
/// \file
/// hisnet.Model: one network's half-car at given values, bound once (the `--network`,
/// `--set`, `--vehicle` and `--host` options of `hisnet tf`, `ss` and `simulate`, with their
/// checks), then evaluated as often as the caller likes: tf at s, Bode data, the state space,
/// time responses. No Python types here; python/module.cpp binds it.

#include <complex>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/host_placement.h"
#include "cli/model_settings.h"
#include "cli/network_model_argument.h"
#include "cli/simulation_case.h"
#include "runtime/models/transfer_matrix.h"
#include "runtime/numerics/state_space.h"

namespace hisnet::python {

class BoundModel {
 public:
  /// `options` are the model options as command-line arguments, e.g. {"--network", "N17",
  /// "--set", "R=1e8"}; parsed and checked as `hisnet ss` parses them.
  explicit BoundModel(const std::vector<std::string>& options);

  const runtime::NetworkModel& model() const { return network_.model; }
  const runtime::VehicleParameters& vehicle() const { return settings_.vehicle; }
  const std::vector<double>& bound() const { return bound_; }
  /// Parameter name -> bound value, in the model's parameter order.
  std::vector<std::pair<std::string, double>> values() const;

  /// H_output,input(s). Throws SingularNetworkError when s is a pole (a non-finite value).
  std::complex<double> tf(std::complex<double> s, int output, int input) const;
  /// tf at each s of `s` (n values) into `out`.
  void tf(const std::complex<double>* s, std::complex<double>* out, std::size_t n, int output,
          int input) const;

  runtime::StateSpace state_space() const;

  /// One load case (its options as command-line arguments, e.g. {"--scenario", "bump"}).
  std::shared_ptr<cli::SimulationRun> simulate(const std::vector<std::string>& case_options) const;

 private:
  struct Options {
    std::string network = "R", vehicle;
    std::vector<std::string> set;
    cli::HostPlacement placement;
  };
  static Options parse(const std::vector<std::string>& options);
  explicit BoundModel(const Options& options);

  cli::NetworkModelArgument network_;
  cli::ModelSettings settings_;
  std::vector<double> bound_;
  /// The closed-form transfer matrix of a branch model (absent for a port model, which is
  /// solved at each s from its port operators).
  std::optional<runtime::TransferMatrix> transfer_;
};

}  // namespace hisnet::python
