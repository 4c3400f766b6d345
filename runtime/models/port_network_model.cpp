#include "runtime/models/port_network_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/errors.h"

namespace hisnet::runtime {

namespace {

bool is_vehicle_parameter(const std::string& name) {
  const auto names = VehicleParameters::names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Copies `first..last` into `to`, dropping trailing exact zeros (the evaluator's padding).
void assign_trimmed(const double* first, const double* last, std::vector<double>& to) {
  while (last > first && *(last - 1) == 0.0) --last;
  to.assign(first, last);  // keeps capacity: no allocation when reused
}

}  // namespace

PortNetworkModel::PortNetworkModel(std::string id, std::string expr, std::string signature,
                                   std::vector<PortParameter> parameters,
                                   std::vector<PipelineEvaluator> pipelines,
                                   std::shared_ptr<const void> keep_alive)
    : id_(std::move(id)),
      expr_(std::move(expr)),
      signature_(std::move(signature)),
      parameters_(std::move(parameters)),
      pipelines_(std::move(pipelines)),
      keep_alive_(std::move(keep_alive)) {
  check_parameters(id_, expr_, parameters_);
  full_car_ = !pipelines_.empty() && !pipelines_.front().corner_chambers.empty();
  for (const auto& pipeline : pipelines_) {
    const std::size_t chambers =
        full_car_ ? pipeline.corner_chambers.size() : pipeline.chambers.size();
    const std::size_t other =
        full_car_ ? pipeline.chambers.size() : pipeline.corner_chambers.size();
    if (pipeline.values == nullptr || pipeline.jacobian == nullptr ||
        static_cast<int>(chambers) != pipeline.shape.ports) {
      throw ModelError("model " + id_ + ": a pipeline evaluator is incomplete (no function, or " +
                       std::to_string(chambers) + " chambers for " +
                       std::to_string(pipeline.shape.ports) + " ports)");
    }
    if (other != 0) {
      throw ModelError("model " + id_ +
                       ": its pipelines mix half-car and full-car chambers; a host is one car's");
    }
  }
}

std::vector<FullCarPipeline> PortNetworkModel::full_car_pipelines(
    const std::vector<double>& bound) const {
  if (!full_car_) {
    throw ModelError("model " + id_ + " (" + expr_ +
                     ") is a half-car host's (its ports are the half car's chambers); the full "
                     "car needs a host whose ports are the corner chambers (docs/MODEL.md §3.9)");
  }
  std::vector<PortOperator> ops;
  operators_into(bound, ops);
  std::vector<FullCarPipeline> out(ops.size());
  for (std::size_t k = 0; k < ops.size(); ++k) {
    out[k].chambers = pipelines_[k].corner_chambers;
    out[k].den = ops[k].den;
    out[k].num = ops[k].num;
  }
  return out;
}

void PortNetworkModel::check_parameters(const std::string& id, const std::string& expr,
                                        const std::vector<PortParameter>& parameters) {
  for (const auto& p : parameters) {
    if (p.role == PortParameterRole::Design && is_vehicle_parameter(p.name)) {
      throw ParameterError("model " + id + " (" + expr + "): design parameter '" + p.name +
                           "' has the name of a vehicle parameter, so a value set for it would "
                           "be ambiguous; rename the candidate element or set a parameter suffix");
    }
    if (p.role == PortParameterRole::Vehicle) (void)VehicleParameters::spec(p.vehicle_parameter);
  }
}

std::vector<std::string> PortNetworkModel::parameter_names() const {
  std::vector<std::string> out;
  for (const auto& p : parameters_) out.push_back(p.name);
  return out;
}

std::vector<std::string> PortNetworkModel::design_parameters() const {
  std::vector<std::string> out;
  for (const auto& p : parameters_) {
    if (p.role == PortParameterRole::Design) out.push_back(p.name);
  }
  return out;
}

std::vector<double> PortNetworkModel::bind(const VehicleParameters& vehicle,
                                           const std::map<std::string, double>& values) const {
  for (const auto& entry : values) {
    // Named, not a structured binding: clang 14 cannot capture a binding in the lambda below.
    const std::string& name = entry.first;
    const double v = entry.second;
    const bool known = std::any_of(parameters_.begin(), parameters_.end(),
                                   [&](const PortParameter& p) { return p.name == name; });
    if (!known) {
      std::string list;
      for (const auto& p : parameters_) list += (list.empty() ? "" : ", ") + p.name;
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
    if (auto it = values.find(p.name); it != values.end()) {
      out.push_back(it->second);
    } else if (p.default_value) {
      out.push_back(*p.default_value);
    } else if (p.role == PortParameterRole::Vehicle) {
      out.push_back(vehicle.get(p.vehicle_parameter));
    } else {
      throw ParameterError("model " + id_ + " (" + expr_ + "): parameter '" + p.name +
                           "' has no value; set it, e.g. --set " + p.name + "=VALUE");
    }
  }
  return out;
}

void PortNetworkModel::check(std::size_t k, const std::vector<double>& bound) const {
  if (k >= pipelines_.size()) {
    throw ModelError("model " + id_ + " has " + std::to_string(pipelines_.size()) +
                     " pipelines; there is no pipeline " + std::to_string(k));
  }
  if (bound.size() != parameters_.size()) {
    throw ModelError("model " + id_ + ": expected " + std::to_string(parameters_.size()) +
                     " bound values, got " + std::to_string(bound.size()));
  }
}

void PortNetworkModel::coefficients(std::size_t k, const std::vector<double>& bound,
                                    std::vector<double>& out) const {
  check(k, bound);
  out.resize(static_cast<std::size_t>(pipelines_[k].shape.output_count()));
  pipelines_[k].values(bound.data(), out.data());
}

void PortNetworkModel::coefficient_jacobian(std::size_t k, const std::vector<double>& bound,
                                            std::vector<double>& out) const {
  check(k, bound);
  out.resize(static_cast<std::size_t>(pipelines_[k].shape.output_count()) * parameters_.size());
  pipelines_[k].jacobian(bound.data(), out.data());
}

std::vector<PortOperator> PortNetworkModel::port_operators(const std::vector<double>& bound) const {
  std::vector<PortOperator> out;
  port_operators(bound, out);
  return out;
}

void PortNetworkModel::port_operators(const std::vector<double>& bound,
                                      std::vector<PortOperator>& out) const {
  if (full_car_) {  // its chambers are the corner chambers, which a PortOperator cannot hold
    throw ModelError("model " + id_ + " (" + expr_ +
                     ") is a full-car host's: its pipelines are full_car_pipelines(), not "
                     "half-car port operators");
  }
  operators_into(bound, out);
}

void PortNetworkModel::operators_into(const std::vector<double>& bound,
                                      std::vector<PortOperator>& out) const {
  thread_local std::vector<double> scratch;
  out.resize(pipelines_.size());
  for (std::size_t k = 0; k < pipelines_.size(); ++k) {
    coefficients(k, bound, scratch);
    const PortOperatorShape& shape = pipelines_[k].shape;
    PortOperator& h = out[k];
    h.chambers = pipelines_[k].chambers;
    const double* at = scratch.data();
    assign_trimmed(at, at + shape.deg_den + 1, h.den);
    at += shape.deg_den + 1;
    const auto ports = static_cast<std::size_t>(shape.ports);
    h.num.resize(ports * ports);
    for (std::size_t i = 0; i < ports; ++i) {
      for (std::size_t j = i; j < ports; ++j) {
        assign_trimmed(at, at + shape.deg_num + 1, h.num[i * ports + j]);
        if (j != i) h.num[j * ports + i] = h.num[i * ports + j];
        at += shape.deg_num + 1;
      }
    }
  }
}

}  // namespace hisnet::runtime
