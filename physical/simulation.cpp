#include "physical/simulation.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "runtime/numerics/number_format.h"

namespace hisnet::physical {
namespace {

using runtime::format_number;

class BoundSystem final : public OdeSystem {
 public:
  BoundSystem(const PhysicalHisModel& m, const Excitation& e) : model_(m), excitation_(e) {}
  int size() const override { return model_.size(); }
  int rhs(double t, const double* y, double* dy) const override {
    return model_.derivatives(y, input(t), dy);
  }
  void begin_segment(double, double end) const override { segment_end_ = end; }
  std::vector<std::string> state_names() const override { return model_.state_names(); }
  std::vector<double> nominal_magnitudes() const override { return model_.nominal_magnitudes(); }
  ExcitationSample input(double t) const {
    return excitation_.at(t, t >= segment_end_ - 1e-12 * std::max(1.0, segment_end_));
  }

 private:
  const PhysicalHisModel& model_;
  const Excitation& excitation_;
  mutable double segment_end_ = 0.0;
};

}  // namespace

void LimitReport::add(double t, const LimitSample& s, const PhysicalHisModel& model) {
  if (s.device_travel_ratio > max_device_travel_ratio) {
    max_device_travel_ratio = s.device_travel_ratio;
    device = s.device_index >= 0 ? model.device_names()[static_cast<std::size_t>(s.device_index)]
                                 : std::string();
  }
  if (s.device_travel_ratio > 1.0 && travel_exceeded_at < 0.0) travel_exceeded_at = t;
  min_liquid_volume = std::min(min_liquid_volume, s.min_liquid_volume);
  if (s.min_liquid_volume <= 0.0 && bottomed_at < 0.0) bottomed_at = t;
  min_pressure = std::min(min_pressure, s.min_pressure);
  if (s.min_pressure < model.parameters().cavitation_pressure && cavitation_at < 0.0)
    cavitation_at = t;
  max_stroke_ratio = std::max(max_stroke_ratio, s.stroke_ratio);
  if (s.stroke_ratio > 1.0 && stroke_exceeded_at < 0.0) stroke_exceeded_at = t;
  min_tyre_load = std::min(min_tyre_load, s.min_tyre_load);
  if (s.min_tyre_load <= 0.0 && lift_off_at < 0.0) lift_off_at = t;
}

namespace {

// Six significant digits: the flags are for reading (the exact extremes are in to_json()).
std::string brief(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace

std::vector<std::string> LimitReport::flags(const PhysicalHisModel& model,
                                            const std::string& run) const {
  std::vector<std::string> out;
  const std::string where = run.empty() ? "" : run + ": ";
  if (travel_exceeded_at >= 0.0)
    out.push_back(where + "dual-spring device '" + device + "' left its travel limit ±" +
                  brief(model.branch_device(device).parameters().travel_limit) +
                  " m (peak |x|/x_max = " + brief(max_device_travel_ratio) + ", first at t = " +
                  brief(travel_exceeded_at) + " s); the end stops carried the load");
  if (bottomed_at >= 0.0)
    out.push_back(where + "accumulator bladder bottomed out (liquid volume " +
                  brief(min_liquid_volume) + " m^3 <= 0, first at t = " + brief(bottomed_at) +
                  " s)");
  if (cavitation_at >= 0.0)
    out.push_back(where + "pressure fell to " + brief(min_pressure) +
                  " Pa absolute, below cavitation_pressure = " +
                  brief(model.parameters().cavitation_pressure) +
                  " Pa (first at t = " + brief(cavitation_at) + " s)");
  if (stroke_exceeded_at >= 0.0)
    out.push_back(where + "strut travel exceeded the cylinder's half stroke " +
                  brief(0.5 * model.parameters().cylinder_stroke) + " m (peak ratio " +
                  brief(max_stroke_ratio) + ", first at t = " + brief(stroke_exceeded_at) + " s)");
  if (lift_off_at >= 0.0)
    out.push_back(where + "a tyre lost contact (its load law reached " + brief(min_tyre_load) +
                  " N, first at t = " + brief(lift_off_at) + " s): the wheel left the road");
  return out;
}

double LimitReport::violation(const PhysicalHisModel& model, const LimitPolicy& policy) const {
  double v = std::max(max_device_travel_ratio - 1.0, max_stroke_ratio - 1.0);
  v = std::max(v, -min_liquid_volume / model.accumulator().static_liquid_volume());
  if (!policy.allow_cavitation) {
    const double p_cav = model.parameters().cavitation_pressure;
    v = std::max(v, (p_cav - min_pressure) / p_cav);
  }
  if (!policy.allow_lift_off) {
    const double static_load = std::min(model.loads().tyre_load_L, model.loads().tyre_load_R);
    v = std::max(v, -min_tyre_load / static_load);
  }
  return v;
}

nlohmann::json LimitReport::to_json() const {
  auto time_or_null = [](double t) { return t < 0.0 ? nlohmann::json() : nlohmann::json(t); };
  nlohmann::json j;
  j["max_device_travel_ratio"] = max_device_travel_ratio;
  if (!device.empty()) j["device"] = device;
  j["travel_exceeded_at_s"] = time_or_null(travel_exceeded_at);
  j["min_accumulator_liquid_volume_m3"] = min_liquid_volume;
  j["bottomed_at_s"] = time_or_null(bottomed_at);
  j["min_pressure_pa"] = min_pressure;
  j["cavitation_at_s"] = time_or_null(cavitation_at);
  j["max_stroke_ratio"] = max_stroke_ratio;
  j["stroke_exceeded_at_s"] = time_or_null(stroke_exceeded_at);
  j["min_tyre_load_n"] = min_tyre_load;
  j["lift_off_at_s"] = time_or_null(lift_off_at);
  return j;
}

RunResult simulate(const PhysicalHisModel& model, const Excitation& excitation,
                   const RunOptions& options, const std::string& context) {
  const auto start = std::chrono::steady_clock::now();
  BoundSystem system(model, excitation);
  RunResult r;
  r.excitation = excitation.name();
  const double h = options.solver.sample_step;
  const double T = excitation.duration();
  const auto expected = static_cast<Eigen::Index>(std::floor(T / h + 1e-9)) + 2;
  if (options.trace) {
    r.outputs.resize(expected, kNumOutputs);
    r.time.reserve(static_cast<std::size_t>(expected));
  }
  std::array<double, kNumOutputs> sum_sq{};
  Eigen::Index count = 0;
  double out[kNumOutputs];
  auto observe = [&](double t, const double* y) {
    const ExcitationSample in = system.input(t);
    model.outputs(y, in, out);
    for (int i = 0; i < kNumOutputs; ++i) {
      r.peak_abs[static_cast<std::size_t>(i)] =
          std::max(r.peak_abs[static_cast<std::size_t>(i)], std::abs(out[i]));
      sum_sq[static_cast<std::size_t>(i)] += out[i] * out[i];
    }
    r.limits.add(t, model.limits(y, in), model);
    if (options.trace) {
      if (count >= r.outputs.rows()) r.outputs.conservativeResize(count + 16, kNumOutputs);
      for (int i = 0; i < kNumOutputs; ++i) r.outputs(count, i) = out[i];
      r.time.push_back(t);
    }
    if (options.observe) options.observe(t, y, in);
    ++count;
    return !(options.stop_at_limit && r.limits.violation(model, options.policy) > 0.0);
  };
  std::vector<double> y = model.initial_state();
  r.stats = integrate(system, y, T, excitation.breakpoints(), observe, options.solver, context);
  r.stopped_at = r.stats.stopped_at;
  if (options.trace) r.outputs.conservativeResize(count, kNumOutputs);
  for (int i = 0; i < kNumOutputs; ++i)
    r.rms[static_cast<std::size_t>(i)] =
        count > 0 ? std::sqrt(sum_sq[static_cast<std::size_t>(i)] / static_cast<double>(count))
                  : 0.0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace hisnet::physical
