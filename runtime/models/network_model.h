#pragma once
/// \file
/// A candidate HIS: the half-car host with one network Z_N(s) in place of each pipeline's
/// accumulator-inlet resistance, in series with the accumulator C_A (docs/MODEL.md §3.2). Binds
/// parameter values to the generated evaluators (generated/: the host transfer functions and
/// the network's branch operator G = s Z_N + 1/C_A) and gives the transfer-function matrix, the
/// state space and the poles. Models compiled at run time (runtime/jit) plug in the same way.

#include <complex>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "runtime/models/transfer_matrix.h"
#include "runtime/numerics/state_space.h"
#include "runtime/numerics/state_space_derivative.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "runtime/vehicle/parameters.h"
#include "runtime/vehicle/port_operator.h"

namespace hisnet::runtime {

class PortNetworkModel;

/// Signature of every generated evaluator (generated/catalogue.h).
using EvaluatorFunction = void (*)(const double* in, double* out) noexcept;

/// The host evaluator and the branch degrees it accepts.
struct HostModel {
  std::string name;
  EvaluatorFunction tf = nullptr;
  int deg_p = 0, deg_q = 0;
  int deg_den = 0;  ///< degree of the shared denominator (from the host's layout function)
  std::shared_ptr<const void> keep_alive;  ///< holds a loaded library open
};

class NetworkModel {
 public:
  /// id: "N1".., expr: canonical network text, parameters: element names then "C_A".
  /// branch_jacobian_evaluator: the branch evaluator's exact Jacobian (<symbol>_jacobian of
  /// generated/ or of a compiled library), or nullptr when there is none.
  NetworkModel(std::string id, std::string expr, std::vector<std::string> parameters,
               EvaluatorFunction branch_evaluator, HostModel host,
               std::shared_ptr<const void> keep_alive = nullptr,
               EvaluatorFunction branch_jacobian_evaluator = nullptr);

  /// Shorthands for runtime::BuiltinModels::instance() (runtime/models/builtin_models.h):
  /// all(), a built-in by id ("benchmark", "N12") or by network ("R + (I | C)" in any spelling,
  /// matched by structure; the network R is the benchmark; throws OptionError when there is
  /// none), host().
  /// A model whose candidate sits anywhere in a host netlist's pipelines (issue 13): the state
  /// space is built from the pipelines' port operators H = s Z
  /// (runtime/vehicle/half_car_port_model.h), not from a branch operator. parameters(): the
  /// port model's design parameters, then C_A when the host has a parameter bound to the
  /// vehicle's C_A (the accumulator, which the study optimises with the candidate). Every other
  /// host parameter takes the vehicle's value (R_u, R_l, R_a) or the netlist's on every call.
  /// Such a model has no branch operator, no branch Jacobian (the study's optimiser then runs
  /// derivative-free) and no closed-form transfer matrix (its frequency response is
  /// frequency_response()). Throws ModelError for a host parameter with neither.
  static NetworkModel from_ports(std::shared_ptr<const PortNetworkModel> ports);
  /// A stand-in for a model whose evaluators could not be built (the JIT's compiler failed): it
  /// has the id, text and parameters of the model it stands for and no evaluator; every
  /// evaluation (branch, state space, frequency response, ...) throws InternalError with
  /// `reason`. A design study reports such a candidate "failed" with the reason and goes on
  /// (docs/DESIGN.md, "A candidate that fails").
  static NetworkModel unavailable(std::string id, std::string expr,
                                  std::vector<std::string> parameters, std::string reason);
  /// False for an unavailable() model.
  bool is_available() const { return unavailable_.empty(); }
  /// Why the model is unavailable (empty when it is available).
  const std::string& unavailable_reason() const { return unavailable_; }
  /// The port model of from_ports(), or nullptr for a branch model.
  const PortNetworkModel* port_model() const { return port_.get(); }
  bool is_port_model() const { return port_ != nullptr; }

  static std::vector<NetworkModel> builtin();
  static NetworkModel find_builtin(const std::string& id_or_expr);
  static HostModel builtin_host();

  const std::string& id() const { return id_; }
  const std::string& expr() const { return expr_; }
  /// What the model's evaluators are built from: expr() unless set otherwise (a netlist's
  /// canonical structure). Resumable runs key stored results on it.
  const std::string& signature() const { return signature_.empty() ? expr_ : signature_; }
  void set_signature(std::string signature) { signature_ = std::move(signature); }
  /// Network element names then C_A.
  const std::vector<std::string>& parameters() const { return parameters_; }
  /// Element values the model starts from: {"C_A": C_A}, each vehicle default
  /// (vehicle_defaults(), e.g. the benchmark's {"R": R_a}) and the model's own element defaults
  /// (set_element_defaults).
  std::map<std::string, double> default_values(const VehicleParameters& vehicle) const;
  /// Elements whose value, when the caller leaves it unset, is a vehicle parameter's: element
  /// name -> vehicle parameter name. The benchmark has {"R": "R_a"} (the accumulator-inlet
  /// resistance it stands for); other models none. Throws ParameterError for a name that is not
  /// a parameter of the model or not a vehicle parameter.
  void set_vehicle_defaults(const std::map<std::string, std::string>& element_to_vehicle);
  const std::map<std::string, std::string>& vehicle_defaults() const { return vehicle_defaults_; }
  /// Values that bind() uses for elements the caller leaves unset (e.g. the values written in a
  /// netlist). Every name must be a parameter; throws ParameterError otherwise or for values
  /// that are not finite and > 0.
  void set_element_defaults(const std::map<std::string, double>& defaults);

  /// Checks that `values` binds every parameter (C_A may be omitted: the vehicle's C_A; so may
  /// an element with a default value or a vehicle default), with
  /// finite positive values and no unknown names; returns them in parameters() order.
  std::vector<double> bind(const VehicleParameters& vehicle,
                           const std::map<std::string, double>& values) const;

  /// G(s) = P/Q of one pipeline for bound values.
  BranchOperator branch(const std::vector<double>& bound) const;
  /// Number of branch coefficients the branch evaluator writes: P0..P<deg_p>, Q0..Q<deg_q> of
  /// the host's degrees (zero-padded, unlike branch(), which drops trailing zeros).
  int branch_coefficient_count() const { return host_.deg_p + host_.deg_q + 2; }
  /// The branch evaluator's exact Jacobian (generated symbolically, codegen/emitter.h), or
  /// nullptr when the model has none. Called as f(bound.data(), out) with out holding
  /// branch_coefficient_count() × parameters().size() doubles.
  EvaluatorFunction branch_jacobian_function() const { return branch_jacobian_; }
  bool has_branch_jacobian() const { return branch_jacobian_ != nullptr; }
  /// d coefficient_i / d bound_j for bound values, row-major into `out` (resized to
  /// branch_coefficient_count() × parameters().size(); allocation-free once it has that size):
  /// out[i * parameters().size() + j], rows i = P0..P<deg_p>, Q0..Q<deg_q> of the host's
  /// degrees (as branch_coefficient_count()), columns j = parameters(). Throws ModelError when the
  /// model has no Jacobian or `bound` has the wrong size.
  void branch_jacobian(const std::vector<double>& bound, std::vector<double>& out) const;
  /// The state space with its exact derivative with respect to every parameter (element values
  /// and C_A, parameters() order), in the realisation of runtime/vehicle/half_car_sensitivity.h
  /// (smooth in the parameters; outputs equal state_space()'s to rounding). Throws ModelError when
  /// the model has no branch Jacobian.
  void state_space_with_derivatives(const VehicleParameters& vehicle,
                                    const std::vector<double>& bound, StateSpace& out,
                                    std::vector<StateSpaceDerivative>& derivatives) const;
  /// Transfer-function coefficients for bound values (allocation aside, a host call).
  TransferMatrix transfer_matrix(const VehicleParameters& vehicle,
                                 const std::vector<double>& bound) const;
  /// The 9 x 3 transfer matrix at complex s (outputs and inputs of half_car_model.h): the
  /// closed form's coefficients evaluated for a branch model, the direct Laplace-domain solve of
  /// the port operators (half_car_port_frequency_response) for a port model.
  Eigen::MatrixXcd frequency_response(const VehicleParameters& vehicle,
                                      const std::vector<double>& bound,
                                      std::complex<double> s) const;
  /// The port operators of every pipeline for bound values (a half-car host's port model only;
  /// ModelError otherwise).
  std::vector<PortOperator> port_operators(const VehicleParameters& vehicle,
                                           const std::vector<double>& bound) const;
  /// True for a port model of a full-car host (its ports are corner chambers, issue 17): it
  /// has no half-car state space or frequency response, only full_car_pipelines().
  bool is_full_car_host_model() const;
  /// A full-car host's pipelines for bound values, for full_car_port_state_space (ModelError
  /// for any other model).
  std::vector<FullCarPipeline> full_car_pipelines(const VehicleParameters& vehicle,
                                                  const std::vector<double>& bound) const;

  /// The state space (runtime/vehicle/half_car_model.h) for bound values.
  StateSpace state_space(const VehicleParameters& vehicle, const std::vector<double>& bound) const;
  /// The same into `out`, reusing its storage: allocation-free once `out` has the layout. When it
  /// throws, `out` is unspecified.
  void state_space(const VehicleParameters& vehicle, const std::vector<double>& bound,
                   StateSpace& out) const;

 private:
  /// Runs the branch evaluator into g (trailing zero coefficients dropped), reusing scratch.
  void branch_into(const std::vector<double>& bound, std::vector<double>& scratch,
                   BranchOperator& g) const;
  /// Throws ModelError naming `what` for a port model (it has no branch operator).
  void require_branch_model(const char* what) const;
  /// Throws InternalError with the reason for an unavailable() model.
  void require_available() const;
  /// Throws ModelError for a full-car host's port model, naming `what` it has not.
  void require_half_car_ports(const char* what) const;
  /// The port model's bound vector (its parameters() order) from this model's bound values.
  void port_bound(const VehicleParameters& vehicle, const std::vector<double>& bound,
                  std::vector<double>& out) const;

  std::string id_, expr_, signature_;
  std::string unavailable_;  ///< why the evaluators could not be built (unavailable())
  std::vector<std::string> parameters_;
  std::map<std::string, double> element_defaults_;
  std::map<std::string, std::string> vehicle_defaults_;
  EvaluatorFunction branch_;
  HostModel host_;
  std::shared_ptr<const void> keep_alive_;
  EvaluatorFunction branch_jacobian_ = nullptr;
  /// Port model: its model, and for each of its parameters where the value comes from: an index
  /// into parameters() (>= 0), the vehicle parameter port_vehicle_[i] (-1) or the netlist's value
  /// port_fixed_[i] (-2).
  std::shared_ptr<const PortNetworkModel> port_;
  std::vector<int> port_source_;
  std::vector<std::string> port_vehicle_;
  std::vector<double> port_fixed_;
};

/// Host evaluator inputs for a vehicle and the two branch operators (padded to the host's
/// degrees; throws ModelError when a branch needs more).
std::vector<double> host_inputs(const HostModel& host, const VehicleParameters& vehicle,
                                const BranchOperator& a, const BranchOperator& b);
/// Runs the host evaluator and unpacks its outputs.
TransferMatrix evaluate_host(const HostModel& host, const VehicleParameters& vehicle,
                             const BranchOperator& a, const BranchOperator& b);

}  // namespace hisnet::runtime
