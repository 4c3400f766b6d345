#pragma once
/// \file
/// A HIS whose pipelines are any host netlist with candidates placed anywhere in it (issue 13;
/// docs/DESIGN.md "Any location: hosts, pipelines, placements"): the loaded pipeline evaluators
/// (codegen/models/port_model.h derives, compiles and caches them) and what they need to be
/// bound. Each pipeline evaluator writes the port operator H = s Z of one pipeline over a common
/// denominator (runtime/vehicle/port_operator.h); all of a model's evaluators read the same
/// bound parameter vector, parameters() order. No GiNaC.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "network/element.h"
#include "runtime/models/network_model.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "runtime/vehicle/parameters.h"
#include "runtime/vehicle/port_operator.h"

namespace hisnet::runtime {

/// What a parameter of a port model is.
enum class PortParameterRole {
  Design,   ///< a candidate element value: a design variable
  Vehicle,  ///< a host parameter named like a vehicle parameter (R_u, R_l, R_a, C_A): bound from it
  Host,     ///< any other host parameter: its value in the netlist, or set by the caller
};

struct PortParameter {
  std::string name;
  ElementKind kind = ElementKind::Resistance;
  PortParameterRole role = PortParameterRole::Host;
  std::string vehicle_parameter;        ///< Vehicle: the VehicleParameters name it is bound to
  std::optional<double> default_value;  ///< a value written in the netlist, if any
  /// SI unit of the value, by element kind ("Pa s/m^3", "kg/m^4", "m^3/Pa").
  const char* unit() const { return kind_unit(kind); }
};

/// One pipeline's loaded evaluators: values (the layout of port_operator.h) and the exact
/// Jacobian of every value with respect to every parameter. The chambers of its ports, in port
/// order, are the half car's (`chambers`) or, for a full-car host (issue 17), the full car's
/// (`corner_chambers`); the other list is empty.
struct PipelineEvaluator {
  std::vector<Chamber> chambers;
  std::vector<CornerChamber> corner_chambers;
  PortOperatorShape shape;
  EvaluatorFunction values = nullptr;
  EvaluatorFunction jacobian = nullptr;  ///< out[i * parameters + j] = d out_i / d bound_j
};

class PortNetworkModel {
 public:
  /// `expr` says what was placed where (for reports); `signature` is the structure the
  /// evaluators are built from. Throws ModelError for an evaluator without functions, with
  /// chambers that do not match its shape, or with half-car and full-car chambers in one model,
  /// ParameterError for a design parameter named like a vehicle parameter (a value set for it would
  /// be ambiguous).
  PortNetworkModel(std::string id, std::string expr, std::string signature,
                   std::vector<PortParameter> parameters, std::vector<PipelineEvaluator> pipelines,
                   std::shared_ptr<const void> keep_alive = nullptr);

  /// True when the pipelines' chambers are the full car's corner chambers (a full-car host:
  /// runtime/vehicle/full_car_port_model.h), false for the half car's.
  bool full_car() const { return full_car_; }

  /// The parameter checks of the constructor, for a provider to run before it compiles anything.
  static void check_parameters(const std::string& id, const std::string& expr,
                               const std::vector<PortParameter>& parameters);

  const std::string& id() const { return id_; }
  const std::string& expr() const { return expr_; }
  const std::string& signature() const { return signature_; }
  const std::vector<PortParameter>& parameters() const { return parameters_; }
  std::vector<std::string> parameter_names() const;
  /// The names of the Design parameters, parameters() order.
  std::vector<std::string> design_parameters() const;
  const std::vector<PipelineEvaluator>& pipelines() const { return pipelines_; }

  /// The bound vector in parameters() order: a value from `values`, else the netlist's value,
  /// else (Vehicle) the vehicle's. Throws ParameterError for an unknown name, a value that is not
  /// finite and > 0, or a parameter left without a value.
  std::vector<double> bind(const VehicleParameters& vehicle,
                           const std::map<std::string, double>& values) const;

  /// Every pipeline's H = s Z for bound values (den and each num with trailing zero padding
  /// dropped; num full k×k, symmetric). Throws ModelError when `bound` has the wrong size or
  /// the model is a full-car host's (use full_car_pipelines()).
  std::vector<PortOperator> port_operators(const std::vector<double>& bound) const;
  /// The same into `out`, reusing its storage: allocation-free once `out` has the layout.
  void port_operators(const std::vector<double>& bound, std::vector<PortOperator>& out) const;
  /// A full-car host's pipelines for full_car_port_state_space: each H = s Z with its corner
  /// chambers. Throws ModelError when the model is a half car's or `bound` has the wrong size.
  std::vector<FullCarPipeline> full_car_pipelines(const std::vector<double>& bound) const;

  /// The raw outputs of pipeline `k`'s evaluator (shape.output_count() values) into `out`.
  void coefficients(std::size_t k, const std::vector<double>& bound,
                    std::vector<double>& out) const;
  /// d coefficient_i / d bound_j of pipeline `k`, row-major into `out` (resized to
  /// shape.output_count() × parameters().size()): rows as coefficients(), columns parameters().
  void coefficient_jacobian(std::size_t k, const std::vector<double>& bound,
                            std::vector<double>& out) const;

 private:
  void check(std::size_t k, const std::vector<double>& bound) const;
  /// Every pipeline's den and num into `out` (its chambers the half car's, empty for a full-car
  /// host): port_operators() and full_car_pipelines() both read it.
  void operators_into(const std::vector<double>& bound, std::vector<PortOperator>& out) const;

  std::string id_, expr_, signature_;
  std::vector<PortParameter> parameters_;
  std::vector<PipelineEvaluator> pipelines_;
  std::shared_ptr<const void> keep_alive_;
  bool full_car_ = false;
};

}  // namespace hisnet::runtime
