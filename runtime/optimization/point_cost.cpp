// evaluate_point and evaluate_point_with_gradient (point_cost.h): the design cost of one bound
// model point, alone or with its exact gradient; both refuse the same unreliable points.
#include <cmath>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/optimization/point_cost.h"

namespace hisnet::optimization {

namespace {

// The poles-based check both evaluations share: empty when the fastest pole is within
// max_pole_magnitude (infinity disables it), else why the point is refused.
std::string pole_check(const runtime::StateSpace& ss, const Eigen::VectorXcd& poles,
                       double max_pole_magnitude) {
  if (!std::isfinite(max_pole_magnitude) || ss.num_states() == 0) return "";
  const double fastest = poles.cwiseAbs().maxCoeff();
  if (fastest <= max_pole_magnitude) return "";
  return "numerically unreliable: fastest pole |p| = " + runtime::format_number(fastest) +
         " rad/s exceeds max_pole_magnitude = " + runtime::format_number(max_pole_magnitude) +
         " rad/s";
}

// What every point's cost shares once it is ok: J and the force and roll extremes of a
// DesignCost or a FullCarDesignCost.
template <class Cost>
void take_common(const Cost& r, PointCost& out) {
  out.ok = true;
  out.J = r.J;
  out.force_max = r.force_max;
  out.force_min = r.force_min;
  out.roll_max = r.roll_max;
  out.roll_min = r.roll_min;
  out.peak_roll = r.peak_roll();
}

// The full car's point (docs/MODEL.md §5.8): the model's branch in the layout's pipelines, or a
// full-car host's own pipelines (§3.9).
PointCost evaluate_full_car_point(const runtime::NetworkModel& model,
                                  const runtime::VehicleParameters& vehicle,
                                  const FullCarDesignEvaluator& evaluator,
                                  const std::vector<double>& bound,
                                  runtime::ChannelWorkspace& workspace, double max_pole_magnitude) {
  PointCost out;
  out.full_car = true;
  runtime::StateSpace ss;
  try {
    ss = evaluator.state_space(model, vehicle, bound);
  } catch (const runtime::ModelError& e) {
    out.message = std::string("invalid model: ") + e.what();
    return out;
  }
  const Eigen::VectorXcd p = runtime::poles(ss);
  if (std::string why = pole_check(ss, p, max_pole_magnitude); !why.empty()) {
    out.message = std::move(why);
    return out;
  }
  const FullCarDesignCost r = evaluator.evaluate(ss, p, workspace);
  if (!r.ok) {
    out.message = r.message.empty() ? "not evaluable" : r.message;
    return out;
  }
  take_common(r, out);
  out.pitch_max = r.pitch_max;
  out.pitch_min = r.pitch_min;
  out.peak_pitch = r.peak_pitch();
  out.warp = r.warp;
  return out;
}

}  // namespace

PointCost evaluate_point(const runtime::NetworkModel& model,
                         const runtime::VehicleParameters& vehicle,
                         const DesignEvaluator& evaluator, const std::vector<double>& bound,
                         runtime::ChannelWorkspace& workspace, double max_pole_magnitude) {
  if (const FullCarDesignEvaluator* full_car = evaluator.full_car()) {
    return evaluate_full_car_point(model, vehicle, *full_car, bound, workspace, max_pole_magnitude);
  }
  runtime::StateSpace ss;
  try {
    ss = model.state_space(vehicle, bound);
  } catch (const runtime::ModelError& e) {
    PointCost out;
    out.message = std::string("invalid model: ") + e.what();
    return out;
  }
  return evaluate_state_space(ss, evaluator, workspace, max_pole_magnitude);
}

PointCost evaluate_state_space(const runtime::StateSpace& ss, const DesignEvaluator& evaluator,
                               runtime::ChannelWorkspace& workspace, double max_pole_magnitude) {
  PointCost out;
  const Eigen::VectorXcd p = runtime::poles(ss);  // once: pole check and stability test
  if (std::string why = pole_check(ss, p, max_pole_magnitude); !why.empty()) {
    out.message = std::move(why);
    return out;
  }
  const DesignCost r = evaluator.evaluate(ss, p, workspace);
  if (!r.ok) {
    out.message = r.message.empty() ? "not evaluable" : r.message;
    return out;
  }
  take_common(r, out);
  return out;
}

PointCostGradient evaluate_point_with_gradient(const runtime::NetworkModel& model,
                                               const runtime::VehicleParameters& vehicle,
                                               const DesignEvaluator& evaluator,
                                               const std::vector<double>& bound,
                                               runtime::SensitivityWorkspace& workspace,
                                               double max_pole_magnitude) {
  PointCostGradient out;
  PointCost& c = out.cost;
  if (evaluator.full_car() != nullptr) {
    c.full_car = true;
    c.message = "no exact gradient on the full car (its study runs derivative-free)";
    return out;
  }
  thread_local runtime::StateSpace ss;
  thread_local std::vector<runtime::StateSpaceDerivative> dss;
  try {
    model.state_space_with_derivatives(vehicle, bound, ss, dss);
  } catch (const runtime::ModelError& e) {
    c.message = std::string("invalid model: ") + e.what();
    return out;
  }
  return evaluate_state_space_with_gradient(ss, dss, evaluator, workspace, max_pole_magnitude);
}

PointCostGradient evaluate_state_space_with_gradient(
    const runtime::StateSpace& ss, const std::vector<runtime::StateSpaceDerivative>& dss,
    const DesignEvaluator& evaluator, runtime::SensitivityWorkspace& workspace,
    double max_pole_magnitude) {
  PointCostGradient out;
  PointCost& c = out.cost;
  const Eigen::VectorXcd p = runtime::poles(ss);  // the same checks as evaluate_point
  if (std::string why = pole_check(ss, p, max_pole_magnitude); !why.empty()) {
    c.message = std::move(why);
    return out;
  }
  const DesignCostGradient r = evaluator.evaluate_with_gradient(ss, dss, p, workspace);
  if (!r.cost.ok) {
    c.message = r.cost.message.empty() ? "not evaluable" : r.cost.message;
    return out;
  }
  c.ok = true;
  c.J = r.cost.J;
  c.force_max = r.cost.force_max;
  c.force_min = r.cost.force_min;
  c.roll_max = r.cost.roll_max;
  c.roll_min = r.cost.roll_min;
  c.peak_roll = r.cost.peak_roll();
  out.d_J = r.d_J;
  out.d_force_max = r.d_force_max;
  out.d_force_min = r.d_force_min;
  out.d_roll_max = r.d_roll_max;
  out.d_roll_min = r.d_roll_min;
  return out;
}

}  // namespace hisnet::optimization
