#include "runtime/load_cases/full_car_load_cases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/stationary_variance.h"
#include "runtime/numerics/validation.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

constexpr Eigen::Index kRows = 6;

InputHistory zero_history(double duration, double step) {
  const auto samples = static_cast<Eigen::Index>(std::floor(duration / step + 1e-9)) + 1;
  InputHistory h;
  h.step = step;
  h.u = Eigen::MatrixXd::Zero(kRows, samples);
  h.du = Eigen::MatrixXd::Zero(kRows, samples);
  h.du_left = Eigen::MatrixXd::Zero(kRows, samples);
  return h;
}

// Row `from` of a half-car history into row `to` of a full-car one (same step and length).
void copy_row(const InputHistory& from, Eigen::Index from_row, InputHistory& to,
              Eigen::Index to_row) {
  to.u.row(to_row) = from.u.row(from_row);
  to.du.row(to_row) = from.du.row(from_row);
  to.du_left.row(to_row) =
      from.du_left.size() == 0 ? from.du.row(from_row) : from.du_left.row(from_row);
  if (from.mean.size() != 0) {
    if (to.mean.size() == 0) {
      to.mean = Eigen::MatrixXd::Constant(kRows, to.u.cols() - 1,
                                          std::numeric_limits<double>::quiet_NaN());
    }
    to.mean.row(to_row) = from.mean.row(from_row);
  }
}

}  // namespace

InputHistory full_car_bump(const BumpOptions& options, full_car::Corner corner, bool rear_follows,
                           const FullCarParameters& p, double step) {
  p.validate();
  options.validate();
  require_in_interval<OptionError>("bump sample step h", step, {0.0, 1.0, true}, "s");
  BumpOptions front = options;
  front.wheel = Wheel::kLeft;  // row 0 of the half-car history
  const bool follow = rear_follows && (corner == full_car::kFL || corner == full_car::kFR);
  const double delay = p.wheelbase() / options.speed;
  BumpOptions rear = front;
  rear.start_time = options.start_time + delay;
  if (follow) {
    if (rear.start_time > 100.0) {
      throw OptionError("bump.start_time",
                        "the rear wheel would meet the bump at " + format_number(rear.start_time) +
                            " s (start + wheelbase / speed), past the largest start, 100 s");
    }
    const double needed = rear.start_time + options.length / options.speed + 1.0;
    front.duration = rear.duration = std::max(options.duration, needed);
  }
  InputHistory h = zero_history(front.duration, step);
  const InputHistory first = Bump(front).input_history(step);
  if (first.u.cols() != h.u.cols()) throw ModelError("full car bump: sample counts differ");
  copy_row(first, half_car::kZrL, h, corner);
  if (follow) {
    const InputHistory second = Bump(rear).input_history(step);
    copy_row(second, half_car::kZrL, h, corner == full_car::kFL ? full_car::kRL : full_car::kRR);
  }
  return h;
}

InputHistory full_car_fishhook(const FishhookOptions& options, const FullCarParameters& p,
                               double step) {
  p.validate();
  // The half-car's history with m_s and h_r of the full car (only those enter M_x).
  VehicleParameters arm = VehicleParameters::defaults();
  arm.m_s = p.m_s;
  arm.h_r = p.h_r;
  const InputHistory half = Fishhook(options).input_history(arm, step);
  InputHistory h = zero_history(static_cast<double>(half.u.cols() - 1) * step, step);
  copy_row(half, half_car::kMx, h, full_car::kMx);
  return h;
}

void BrakingOptions::validate() const {
  require_in_interval<OptionError>("braking.deceleration_g", deceleration_g, {0.0, 2.0, true}, "g");
  require_in_interval<OptionError>("braking.start_time", start_time, {0.0, 100.0}, "s");
  require_in_interval<OptionError>("braking.ramp", ramp, {0.0, 10.0, true}, "s");
  require_in_interval<OptionError>("braking.duration", duration,
                                   {start_time + ramp, 1e4, true, false}, "s");
  require_in_interval<OptionError>("braking.gravity", gravity, {0.0, 100.0, true}, "m/s^2");
}

namespace {

// One row of a ramp r(t) = 0 before t0, peak (t - t0)/(t1 - t0) on [t0, t1], peak after, with
// one-sided rates and the exact step means of the steps a corner falls inside (the sign of each
// row given).
void fill_ramp(InputHistory& h, const std::vector<std::pair<Eigen::Index, double>>& rows,
               double peak, double t0, double t1) {
  const double step = h.step;
  const auto ramp = [&](double t) {
    return t <= t0 ? 0.0 : t >= t1 ? peak : peak * (t - t0) / (t1 - t0);
  };
  const double slope = peak / (t1 - t0);
  const Eigen::Index n = h.u.cols();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * step;
    for (const auto& [row, sign] : rows) {
      h.u(row, k) = sign * ramp(t);
      h.du(row, k) = t >= t0 && t < t1 ? sign * slope : 0.0;
      h.du_left(row, k) = t > t0 && t <= t1 ? sign * slope : 0.0;
    }
  }
  for (const double corner : {t0, t1}) {
    const auto k = static_cast<Eigen::Index>(std::floor(corner / step));
    const double a = static_cast<double>(k) * step, b = a + step;
    if (k + 1 >= n || !(corner > a + 1e-12 * step && corner < b - 1e-12 * step)) continue;
    if (h.mean.size() == 0) {
      h.mean = Eigen::MatrixXd::Constant(kRows, n - 1, std::numeric_limits<double>::quiet_NaN());
    }
    double integral = 0.0;  // trapezoids between the step's ends and the corners inside it
    double left = a;
    for (const double c : {t0, t1, b}) {
      if (c <= left || c > b) continue;
      integral += 0.5 * (ramp(left) + ramp(c)) * (c - left);
      left = c;
    }
    for (const auto& [row, sign] : rows) h.mean(row, k) = sign * integral / step;
  }
}

}  // namespace

void WarpOptions::validate() const {
  require_in_interval<OptionError>("warp.amplitude", amplitude, {0.0, 0.5, true}, "m");
  require_in_interval<OptionError>("warp.start_time", start_time, {0.0, 100.0}, "s");
  require_in_interval<OptionError>("warp.ramp", ramp, {0.0, 100.0, true}, "s");
  require_in_interval<OptionError>("warp.duration", duration, {start_time + ramp, 1e4, true, false},
                                   "s");
}

InputHistory full_car_warp(const WarpOptions& o, double step) {
  o.validate();
  require_in_interval<OptionError>("warp sample step h", step, {0.0, 1.0, true}, "s");
  InputHistory h = zero_history(o.duration, step);
  fill_ramp(h,
            {{full_car::kZrFL, 1.0},
             {full_car::kZrFR, -1.0},
             {full_car::kZrRL, -1.0},
             {full_car::kZrRR, 1.0}},
            o.amplitude, o.start_time, o.start_time + o.ramp);
  return h;
}

InputHistory full_car_braking(const BrakingOptions& o, const FullCarParameters& p, double step) {
  o.validate();
  p.validate();
  require_in_interval<OptionError>("braking sample step h", step, {0.0, 1.0, true}, "s");
  const double peak = -p.m_s * p.h_cg * o.deceleration_g * o.gravity;  // M_y when held
  InputHistory h = zero_history(o.duration, step);
  fill_ramp(h, {{full_car::kMy, 1.0}}, peak, o.start_time, o.start_time + o.ramp);
  return h;
}

Eigen::VectorXd full_car_road_rms(const StateSpace& ss, const FullCarParameters& p,
                                  const RoughRoadOptions& road) {
  road.validate();
  p.validate();
  namespace fc = full_car;
  const std::array<DelayedTrack, 2> tracks{
      DelayedTrack{input_index(ss, fc::kInputNames[fc::kZrFL]),
                   input_index(ss, fc::kInputNames[fc::kZrRL])},
      DelayedTrack{input_index(ss, fc::kInputNames[fc::kZrFR]),
                   input_index(ss, fc::kInputNames[fc::kZrRR])}};
  const Eigen::VectorXd v =
      stationary_variances(ss, tracks, track_filter(road), p.wheelbase() / road.speed);
  return v.cwiseMax(0.0).cwiseSqrt();
}

}  // namespace hisnet::runtime
