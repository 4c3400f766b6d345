#include "runtime/models/network_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "network/errors.h"
#include "runtime/errors.h"
#include "runtime/models/builtin_models.h"
#include "runtime/models/port_network_model.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/half_car_port_model.h"
#include "runtime/vehicle/half_car_sensitivity.h"
#include "runtime/vehicle/his_geometry.h"

namespace hisnet::runtime {

NetworkModel::NetworkModel(std::string id, std::string expr, std::vector<std::string> parameters,
                           EvaluatorFunction branch_evaluator, HostModel host,
                           std::shared_ptr<const void> keep_alive,
                           EvaluatorFunction branch_jacobian_evaluator)
    : id_(std::move(id)),
      expr_(std::move(expr)),
      parameters_(std::move(parameters)),
      branch_(branch_evaluator),
      host_(std::move(host)),
      keep_alive_(std::move(keep_alive)),
      branch_jacobian_(branch_jacobian_evaluator) {
  // `--set NAME=VALUE` and JSON files address vehicle parameters and element values by name, so
  // an element may not share a vehicle parameter's name (C_A is the accumulator, shared on
  // purpose).
  const auto vehicle_names = VehicleParameters::names();
  for (const auto& p : parameters_) {
    if (p == "C_A") continue;
    for (const auto& v : vehicle_names) {
      if (p == v) {
        throw ParameterError("model " + id_ + " (" + expr_ + "): element parameter '" + p +
                             "' has the name of a vehicle parameter, so a value set for it "
                             "would be ambiguous; rename the element (e.g. " +
                             p + "_N)");
      }
    }
  }
}

NetworkModel NetworkModel::from_ports(std::shared_ptr<const PortNetworkModel> ports) {
  if (ports == nullptr) throw ModelError("NetworkModel::from_ports: no port model");
  std::vector<std::string> parameters = ports->design_parameters();
  const auto& all = ports->parameters();
  const bool has_accumulator = std::any_of(all.begin(), all.end(), [](const PortParameter& p) {
    return p.role == PortParameterRole::Vehicle && p.vehicle_parameter == "C_A";
  });
  if (has_accumulator) parameters.push_back("C_A");
  NetworkModel m(ports->id(), ports->expr(), parameters, nullptr, HostModel{});
  m.set_signature(ports->signature());
  for (const PortParameter& p : all) {
    int source = -2;
    double fixed = 0.0;
    if (p.role == PortParameterRole::Design) {
      source = static_cast<int>(std::find(parameters.begin(), parameters.end(), p.name) -
                                parameters.begin());
    } else if (p.role == PortParameterRole::Vehicle && p.vehicle_parameter == "C_A") {
      source = static_cast<int>(parameters.size()) - 1;
    } else if (p.role == PortParameterRole::Vehicle) {
      source = -1;
    } else if (p.default_value) {
      fixed = *p.default_value;
    } else {
      throw ModelError("model " + m.id_ + ": host parameter '" + p.name +
                       "' has no value; write it in the host netlist (a host parameter that is "
                       "not a vehicle parameter needs one)");
    }
    m.port_source_.push_back(source);
    m.port_vehicle_.push_back(p.role == PortParameterRole::Vehicle ? p.vehicle_parameter : "");
    m.port_fixed_.push_back(fixed);
  }
  // Element values written in a candidate netlist are defaults of the design parameters.
  std::map<std::string, double> defaults;
  for (const PortParameter& p : all) {
    if (p.role == PortParameterRole::Design && p.default_value) defaults[p.name] = *p.default_value;
  }
  m.set_element_defaults(defaults);
  m.port_ = std::move(ports);
  return m;
}

NetworkModel NetworkModel::unavailable(std::string id, std::string expr,
                                       std::vector<std::string> parameters, std::string reason) {
  NetworkModel m(std::move(id), std::move(expr), std::move(parameters), nullptr, HostModel{});
  m.unavailable_ = reason.empty() ? std::string("its evaluators could not be built") : reason;
  return m;
}

void NetworkModel::require_available() const {
  if (unavailable_.empty()) return;
  throw InternalError("model " + id_ + " (" + expr_ + ") is unavailable: " + unavailable_);
}

void NetworkModel::require_branch_model(const char* what) const {
  if (port_ == nullptr) return;
  throw ModelError(std::string("model ") + id_ + " (" + expr_ + ") places its candidate in a " +
                   "host's pipelines (a port model): it has no " + what +
                   "; use its port operators and frequency response");
}

bool NetworkModel::is_full_car_host_model() const { return port_ != nullptr && port_->full_car(); }

void NetworkModel::require_half_car_ports(const char* what) const {
  if (port_ == nullptr || !port_->full_car()) return;
  throw ModelError(std::string("model ") + id_ + " (" + expr_ +
                   ") is a full-car host's (its ports are the corner chambers): it has no " + what +
                   "; use it on the full car (hisnet full-car, design --vehicle-model " +
                   "full-car)");
}

void NetworkModel::port_bound(const VehicleParameters& vehicle, const std::vector<double>& bound,
                              std::vector<double>& out) const {
  if (bound.size() != parameters_.size()) {
    throw ModelError("model " + id_ + ": expected " + std::to_string(parameters_.size()) +
                     " bound values, got " + std::to_string(bound.size()));
  }
  out.resize(port_source_.size());
  for (std::size_t i = 0; i < port_source_.size(); ++i) {
    const int source = port_source_[i];
    out[i] = source >= 0    ? bound[static_cast<std::size_t>(source)]
             : source == -1 ? vehicle.get(port_vehicle_[i])
                            : port_fixed_[i];
  }
}

std::vector<PortOperator> NetworkModel::port_operators(const VehicleParameters& vehicle,
                                                       const std::vector<double>& bound) const {
  require_available();
  if (port_ == nullptr) {
    throw ModelError("model " + id_ + " (" + expr_ + ") is a branch model: it has no port model");
  }
  require_half_car_ports("half-car port operators");
  std::vector<double> full;
  port_bound(vehicle, bound, full);
  return port_->port_operators(full);
}

std::vector<FullCarPipeline> NetworkModel::full_car_pipelines(
    const VehicleParameters& vehicle, const std::vector<double>& bound) const {
  require_available();
  if (port_ == nullptr) {
    throw ModelError("model " + id_ + " (" + expr_ +
                     ") is a branch model: its full-car pipelines are a layout's "
                     "(full_car_port_model.h), not its own");
  }
  std::vector<double> full;
  port_bound(vehicle, bound, full);
  return port_->full_car_pipelines(full);
}

Eigen::MatrixXcd NetworkModel::frequency_response(const VehicleParameters& vehicle,
                                                  const std::vector<double>& bound,
                                                  std::complex<double> s) const {
  if (port_ != nullptr) {
    return half_car_port_frequency_response(vehicle, port_operators(vehicle, bound), s);
  }
  return transfer_matrix(vehicle, bound).evaluate(s);
}

std::vector<NetworkModel> NetworkModel::builtin() { return BuiltinModels::instance().all(); }

HostModel NetworkModel::builtin_host() { return BuiltinModels::instance().host(); }

NetworkModel NetworkModel::find_builtin(const std::string& key) {
  const BuiltinModels& builtins = BuiltinModels::instance();
  if (auto m = builtins.by_id(key)) return *m;
  try {
    // The network R reads as the benchmark here, as it always did on the command line.
    const SpNetwork network = parse_sp_network(key);
    if (structure_key(network) == builtins.benchmark().signature()) return builtins.benchmark();
    if (auto m = builtins.find(network, key)) return *m;
  } catch (const Error&) {
    // not a network: no built-in of that name
  }
  std::string list;
  for (const auto& m : builtins.all()) list += (list.empty() ? "" : ", ") + m.id();
  throw OptionError("no checked-in model '" + key + "'; available: " + list);
}

std::map<std::string, double> NetworkModel::default_values(const VehicleParameters& v) const {
  std::map<std::string, double> out{{"C_A", v.C_A}};
  for (const auto& [element, vehicle_name] : vehicle_defaults_) out[element] = v.get(vehicle_name);
  for (const auto& [name, value] : element_defaults_) out[name] = value;
  return out;
}

void NetworkModel::set_element_defaults(const std::map<std::string, double>& defaults) {
  for (const auto& [name, v] : defaults) {
    bool known = false;
    for (const auto& p : parameters_) known = known || p == name;
    if (!known) {
      throw ParameterError("model " + id_ + " (" + expr_ + ") has no parameter '" + name +
                           "' to give a default value");
    }
    if (!std::isfinite(v) || v <= 0) {
      std::ostringstream os;
      os << "default value " << name << " = " << v << " is out of range; it must be finite and > 0";
      throw ParameterError(os.str());
    }
  }
  element_defaults_ = defaults;
}

void NetworkModel::set_vehicle_defaults(
    const std::map<std::string, std::string>& element_to_vehicle) {
  for (const auto& [element, vehicle_name] : element_to_vehicle) {
    if (std::find(parameters_.begin(), parameters_.end(), element) == parameters_.end()) {
      throw ParameterError("model " + id_ + " (" + expr_ + ") has no parameter '" + element +
                           "' to take a vehicle default");
    }
    (void)VehicleParameters::spec(vehicle_name);  // throws ParameterError for an unknown name
  }
  vehicle_defaults_ = element_to_vehicle;
}

std::vector<double> NetworkModel::bind(const VehicleParameters& vehicle,
                                       const std::map<std::string, double>& values) const {
  for (const auto& [name, v] : values) {
    bool known = false;
    for (const auto& p : parameters_) known = known || p == name;
    if (!known) {
      std::string list;
      for (const auto& p : parameters_) list += (list.empty() ? "" : ", ") + p;
      throw ParameterError("model " + id_ + " (" + expr_ + ") has no parameter '" + name +
                           "'; its parameters are " + list);
    }
    if (!std::isfinite(v) || v <= 0) {
      std::ostringstream os;
      os << "parameter " << name << " = " << v << " is out of range; it must be finite and > 0";
      throw ParameterError(os.str());
    }
  }
  std::vector<double> out;
  for (const auto& p : parameters_) {
    auto it = values.find(p);
    auto def = element_defaults_.find(p);
    if (it != values.end()) {
      out.push_back(it->second);
    } else if (def != element_defaults_.end()) {
      out.push_back(def->second);
    } else if (p == "C_A") {
      out.push_back(vehicle.C_A);
    } else if (auto vd = vehicle_defaults_.find(p); vd != vehicle_defaults_.end()) {
      out.push_back(vehicle.get(vd->second));
    } else {
      throw ParameterError("model " + id_ + " (" + expr_ + "): parameter '" + p +
                           "' has no value; set it, e.g. --set " + p + "=VALUE");
    }
  }
  return out;
}

void NetworkModel::branch_into(const std::vector<double>& bound, std::vector<double>& scratch,
                               BranchOperator& g) const {
  require_available();
  if (bound.size() != parameters_.size()) {
    throw ModelError("model " + id_ + ": expected " + std::to_string(parameters_.size()) +
                     " bound values, got " + std::to_string(bound.size()));
  }
  scratch.resize(static_cast<size_t>(host_.deg_p + host_.deg_q + 2));
  branch_(bound.data(), scratch.data());
  const auto mid = scratch.begin() + host_.deg_p + 1;
  g.P.assign(scratch.begin(), mid);  // assign() keeps capacity: no allocation when reused
  g.Q.assign(mid, scratch.end());
  while (!g.P.empty() && g.P.back() == 0.0) g.P.pop_back();  // trailing zeros of padded degrees
  while (!g.Q.empty() && g.Q.back() == 0.0) g.Q.pop_back();
}

BranchOperator NetworkModel::branch(const std::vector<double>& bound) const {
  require_branch_model("branch operator");
  std::vector<double> scratch;
  BranchOperator g;
  branch_into(bound, scratch, g);
  return g;
}

void NetworkModel::branch_jacobian(const std::vector<double>& bound,
                                   std::vector<double>& out) const {
  require_available();
  if (branch_jacobian_ == nullptr) {
    throw ModelError("model " + id_ + " (" + expr_ + ") has no branch Jacobian");
  }
  if (bound.size() != parameters_.size()) {
    throw ModelError("model " + id_ + ": expected " + std::to_string(parameters_.size()) +
                     " bound values, got " + std::to_string(bound.size()));
  }
  out.resize(static_cast<size_t>(branch_coefficient_count()) * parameters_.size());
  branch_jacobian_(bound.data(), out.data());
}

std::vector<double> host_inputs(const HostModel& host, const VehicleParameters& v,
                                const BranchOperator& a, const BranchOperator& b) {
  const HisGeometry geo = his_geometry(v);
  std::vector<double> in{v.m_s,  v.I_r,  v.m_uL, v.m_uR, v.l_L,   v.l_R,   v.k_L, v.k_R,
                         v.k_tL, v.k_tR, v.c_tL, v.c_tR, geo.A_u, geo.A_l, v.R_u, v.R_l};
  for (const BranchOperator* g : {&a, &b}) {
    if (degree(g->P) > host.deg_p || degree(g->Q) > host.deg_q) {
      throw ModelError("branch operator of degree " + std::to_string(degree(g->P)) + "/" +
                       std::to_string(degree(g->Q)) + " exceeds host " + host.name + " (" +
                       std::to_string(host.deg_p) + "/" + std::to_string(host.deg_q) + ")");
    }
    for (int k = 0; k <= host.deg_p; ++k) {
      in.push_back(k < static_cast<int>(g->P.size()) ? g->P[static_cast<size_t>(k)] : 0.0);
    }
    for (int k = 0; k <= host.deg_q; ++k) {
      in.push_back(k < static_cast<int>(g->Q.size()) ? g->Q[static_cast<size_t>(k)] : 0.0);
    }
  }
  return in;
}

TransferMatrix evaluate_host(const HostModel& host, const VehicleParameters& v,
                             const BranchOperator& a, const BranchOperator& b) {
  const std::vector<double> in = host_inputs(host, v, a, b);
  const int dd = host.deg_den;
  const size_t count = static_cast<size_t>(dd + 1 + 27 * (dd + 2));
  std::vector<double> out(count);
  host.tf(in.data(), out.data());
  TransferMatrix tm;
  size_t at = 0;
  tm.den.assign(out.begin(), out.begin() + dd + 1);
  at += static_cast<size_t>(dd + 1);
  for (auto& row : tm.num) {
    for (auto& entry : row) {
      entry.assign(out.begin() + static_cast<long>(at),
                   out.begin() + static_cast<long>(at) + dd + 2);
      entry = trimmed(entry);
      at += static_cast<size_t>(dd + 2);
    }
  }
  tm.den = trimmed(tm.den);
  return tm;
}

TransferMatrix NetworkModel::transfer_matrix(const VehicleParameters& vehicle,
                                             const std::vector<double>& bound) const {
  require_branch_model("closed-form transfer matrix");
  const BranchOperator g = branch(bound);
  return evaluate_host(host_, vehicle, g, g);
}

StateSpace NetworkModel::state_space(const VehicleParameters& vehicle,
                                     const std::vector<double>& bound) const {
  StateSpace ss;
  state_space(vehicle, bound, ss);
  return ss;
}

void NetworkModel::state_space(const VehicleParameters& vehicle, const std::vector<double>& bound,
                               StateSpace& out) const {
  if (port_ != nullptr) {
    thread_local std::vector<double> full;
    thread_local std::vector<PortOperator> ports;
    require_half_car_ports("half-car state space");
    port_bound(vehicle, bound, full);
    port_->port_operators(full, ports);
    half_car_port_state_space(vehicle, ports, out);
    return;
  }
  // Scratch reused across calls: no allocation in the steady state.
  thread_local std::vector<double> coefficients;
  thread_local BranchOperator g;
  branch_into(bound, coefficients, g);
  half_car_state_space(vehicle, g, g, out);
}

void NetworkModel::state_space_with_derivatives(
    const VehicleParameters& vehicle, const std::vector<double>& bound, StateSpace& out,
    std::vector<StateSpaceDerivative>& derivatives) const {
  thread_local std::vector<double> coefficients, jacobian;
  thread_local BranchOperator g;
  thread_local std::vector<BranchOperatorDerivative> dg;
  branch_jacobian(bound, jacobian);  // first: throws for a model without one
  branch_into(bound, coefficients, g);
  // Rows P0..P<deg_p>, Q0..Q<deg_q>; columns the parameters (branch_jacobian).
  const std::size_t np = parameters_.size();
  const auto rows_P = static_cast<std::size_t>(host_.deg_p + 1);
  const auto rows_Q = static_cast<std::size_t>(host_.deg_q + 1);
  dg.resize(np);
  for (std::size_t j = 0; j < np; ++j) {
    dg[j].P.assign(rows_P, 0.0);
    dg[j].Q.assign(rows_Q, 0.0);
    for (std::size_t i = 0; i < rows_P; ++i) dg[j].P[i] = jacobian[i * np + j];
    for (std::size_t i = 0; i < rows_Q; ++i) dg[j].Q[i] = jacobian[(rows_P + i) * np + j];
  }
  half_car_state_space_with_derivatives(vehicle, g, dg, g, dg, out, derivatives);
}

}  // namespace hisnet::runtime
