#include "runtime/load_cases/fishhook.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <unsupported/Eigen/MatrixFunctions>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMaxReferenceSteerDeg = 30.0;

// (1/(b-a)) int_a^b f by 5-point Gauss-Legendre (f smooth on [a, b]).
template <class F>
double gauss_mean(const F& f, double a, double b) {
  static constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                  0.9061798459386640};
  static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                  0.2369268850561891, 0.2369268850561891};
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += w[i] * f(m + r * x[i]);
  return 0.5 * sum;
}
}  // namespace

void FishhookOptions::validate() const {
  vehicle.validate();
  require_in_interval<OptionError>("fishhook.steering_scalar", steering_scalar, {0.0, 100.0, true},
                                   "-");
  require_in_interval<OptionError>("fishhook.reference_acceleration_g", reference_acceleration_g,
                                   {0.0, 2.0, true}, "g");
  require_in_interval<OptionError>("fishhook.steering_rate", steering_rate, {0.0, 1e5, true},
                                   "deg/s");
  require_in_interval<OptionError>("fishhook.dwell", dwell, {0.0, 100.0}, "s");
  require_in_interval<OptionError>("fishhook.hold", hold, {0.0, 100.0}, "s");
  require_in_interval<OptionError>("fishhook.return_rate", return_rate, {0.0, 1e5, true}, "deg/s");
  require_in_interval<OptionError>("fishhook.steering_ratio", steering_ratio, {0.0, 100.0, true},
                                   "-");
  require_in_interval<OptionError>("fishhook.start_time", start_time, {0.0, 100.0}, "s");
  require_in_interval<OptionError>("fishhook.acceleration_limit_g", acceleration_limit_g,
                                   {0.0, 5.0, true}, "g");
  // The window must reach past the start of the steering (a shorter one simulated nothing and
  // reported zeros).
  require_in_interval<OptionError>("fishhook.duration", duration, {start_time, 1000.0, true}, "s");
  require_in_interval<OptionError>("fishhook.gravity", gravity, {0.0, 100.0, true}, "m/s^2");
  // The linear bicycle model holds for small road-wheel angles: the reference steer (the one that
  // gives reference_acceleration_g in steady state) must stay within kMaxReferenceSteerDeg. A
  // speed of 1e-300 m/s asked for ~1e300 degrees and printed inf.
  const double steer_deg =
      reference_acceleration_g * gravity / BicycleModel(vehicle).steady_state_gain() / kDegToRad;
  if (!(steer_deg > 0.0 && steer_deg <= kMaxReferenceSteerDeg)) {
    throw OptionError("bicycle.speed",
                      format_number(vehicle.speed) + " m/s is too slow for the fishhook: its " +
                          format_number(reference_acceleration_g) + " g reference steer would be " +
                          format_number(steer_deg) +
                          " deg at the road wheels, beyond the linear bicycle model's " +
                          format_number(kMaxReferenceSteerDeg) + " deg");
  }
}

Fishhook::Fishhook(const FishhookOptions& options)
    : options_(options), bicycle_((options.validate(), options.vehicle)) {
  amplitude_deg_ = options_.steering_scalar * reference_handwheel_angle_deg();
  const double A = amplitude_deg_;
  const double ramp = A / options_.steering_rate, ret = A / options_.return_rate;
  breakpoints_[0] = options_.start_time;
  breakpoints_[1] = breakpoints_[0] + ramp;
  breakpoints_[2] = breakpoints_[1] + options_.dwell;
  breakpoints_[3] = breakpoints_[2] + 2.0 * ramp;
  breakpoints_[4] = breakpoints_[3] + options_.hold;
  breakpoints_[5] = breakpoints_[4] + ret;
  segment_start_ = {0.0,
                    breakpoints_[0],
                    breakpoints_[1],
                    breakpoints_[2],
                    breakpoints_[3],
                    breakpoints_[4],
                    breakpoints_[5]};
  angle_at_start_ = {0.0, 0.0, A, A, -A, -A, 0.0};
  slope_ = {0.0, options_.steering_rate, 0.0, -options_.steering_rate,
            0.0, options_.return_rate,   0.0};
  state_at_[0] = Eigen::Vector2d::Zero();
  for (int i = 1; i < 7; ++i) state_at_[i] = propagate(i - 1, segment_start_[i]);
}

double Fishhook::reference_handwheel_angle_deg() const {
  const double a_ref = options_.reference_acceleration_g * options_.gravity;
  return options_.steering_ratio * a_ref / bicycle_.steady_state_gain() / kDegToRad;
}

double Fishhook::amplitude_deg() const { return amplitude_deg_; }

int Fishhook::segment(double t, bool left_sided) const {
  int seg = 0;
  for (int i = 1; i < 7; ++i) {
    if (left_sided ? t > segment_start_[i] : t >= segment_start_[i]) seg = i;
  }
  return seg;
}

// x(t) = Phi(tau) x_i + E0(tau) delta_i + E1(tau) (delta(t) - delta_i), exact for the linear
// steer of segment i: top block row of expm([[A tau, B tau, 0], [0, 0, 1], [0, 0, 0]]).
Eigen::Vector2d Fishhook::propagate(int seg, double t) const {
  const double tau = t - segment_start_[seg];
  const double delta0 = angle_at_start_[seg] * kDegToRad / options_.steering_ratio;
  const double ddelta = slope_[seg] * tau * kDegToRad / options_.steering_ratio;
  if (tau <= 0.0) return state_at_[seg];
  Eigen::Matrix4d Z = Eigen::Matrix4d::Zero();
  Z.topLeftCorner<2, 2>() = bicycle_.A() * tau;
  Z.block<2, 1>(0, 2) = bicycle_.B() * tau;
  Z(2, 3) = 1.0;
  const Eigen::Matrix4d E = Z.exp();
  return E.topLeftCorner<2, 2>() * state_at_[seg] + E.block<2, 1>(0, 2) * delta0 +
         E.block<2, 1>(0, 3) * ddelta;
}

double Fishhook::handwheel_angle(double t) const {
  const int seg = segment(t, false);
  return angle_at_start_[seg] + slope_[seg] * (t - segment_start_[seg]);
}

double Fishhook::handwheel_rate(double t, bool left_sided) const {
  return slope_[segment(t, left_sided)];
}

double Fishhook::road_wheel_angle(double t) const {
  return handwheel_angle(t) * kDegToRad / options_.steering_ratio;
}

Eigen::Vector2d Fishhook::bicycle_state(double t) const { return propagate(segment(t, false), t); }

double Fishhook::linear_lateral_acceleration(double t) const {
  return bicycle_.lateral_acceleration(bicycle_state(t), road_wheel_angle(t));
}

double Fishhook::linear_lateral_acceleration_rate(double t, bool left_sided) const {
  // a_y' = C_ay (A x + B delta) + D_ay delta'.
  const Eigen::Vector2d x = bicycle_state(t);
  const double delta = road_wheel_angle(t);
  const double delta_rate = handwheel_rate(t, left_sided) * kDegToRad / options_.steering_ratio;
  return bicycle_.C_ay() * (bicycle_.A() * x + bicycle_.B() * delta) + bicycle_.D_ay() * delta_rate;
}

double Fishhook::lateral_acceleration(double t) const {
  const double limit = options_.acceleration_limit_g * options_.gravity;
  return std::clamp(linear_lateral_acceleration(t), -limit, limit);
}

double Fishhook::lateral_acceleration_rate(double t, bool left_sided) const {
  const double limit = options_.acceleration_limit_g * options_.gravity;
  if (std::abs(linear_lateral_acceleration(t)) >= limit) return 0.0;
  return linear_lateral_acceleration_rate(t, left_sided);
}

std::vector<double> Fishhook::kinks(double duration) const {
  std::vector<double> out;
  for (double t : breakpoints_) {
    if (t > 0.0 && t < duration) out.push_back(t);
  }
  // Where |a_y| reaches the tyre limit: scanned on a 1 ms grid, then bisected on the exact
  // response (a_y is smooth between handwheel corners, so one crossing per cell at most).
  const double limit = options_.acceleration_limit_g * options_.gravity;
  auto excess = [&](double t) { return std::abs(linear_lateral_acceleration(t)) - limit; };
  const double cell = 1e-3;
  double t0 = 0.0, e0 = excess(0.0);
  for (double t1 = cell; t0 < duration; t1 = std::min(duration, t1 + cell)) {
    const double e1 = excess(t1);
    if ((e0 < 0.0) != (e1 < 0.0)) {
      double lo = t0, hi = t1;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((excess(mid) < 0.0) == (e0 < 0.0) ? lo : hi) = mid;
      }
      out.push_back(0.5 * (lo + hi));
    }
    t0 = t1;
    e0 = e1;
    if (t1 >= duration) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}

InputHistory Fishhook::input_history(const VehicleParameters& p, double step) const {
  require_in_interval<OptionError>("fishhook sample step h", step, {0.0, 1.0, true}, "s");
  const auto samples = static_cast<Eigen::Index>(std::floor(options_.duration / step + 1e-9)) + 1;
  const double arm = p.m_s * p.h_r;  // M_x = m_s h_r a_y (docs/MODEL.md §5.2)
  InputHistory h;
  h.step = step;
  h.u = Eigen::MatrixXd::Zero(3, samples);
  h.du = Eigen::MatrixXd::Zero(3, samples);
  h.du_left = Eigen::MatrixXd::Zero(3, samples);
  const double limit = options_.acceleration_limit_g * options_.gravity;
  const double to_road = kDegToRad / options_.steering_ratio;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * step;
    const Eigen::Vector2d x = bicycle_state(t);
    const double delta = road_wheel_angle(t);
    const double a_lin = bicycle_.lateral_acceleration(x, delta);
    const double state_part = bicycle_.C_ay() * (bicycle_.A() * x + bicycle_.B() * delta);
    const bool clipped = std::abs(a_lin) >= limit;
    h.u(half_car::kMx, k) = arm * std::clamp(a_lin, -limit, limit);
    if (!clipped) {
      h.du(half_car::kMx, k) =
          arm * (state_part + bicycle_.D_ay() * handwheel_rate(t, false) * to_road);
      h.du_left(half_car::kMx, k) =
          arm * (state_part + bicycle_.D_ay() * handwheel_rate(t, true) * to_road);
    }
  }
  // Steps with a corner or a clip point strictly inside get their exact mean (input_history.h).
  const double duration = static_cast<double>(samples - 1) * step;
  const std::vector<double> corners = kinks(duration);
  auto m_x = [&](double t) { return arm * lateral_acceleration(t); };
  for (std::size_t i = 0; i < corners.size();) {
    const auto k = static_cast<Eigen::Index>(std::floor(corners[i] / step));
    const double a = static_cast<double>(k) * step, b = a + step;
    std::vector<double> cuts{a};
    for (; i < corners.size() && corners[i] < b; ++i) {
      if (corners[i] > a + 1e-12 * step && corners[i] < b - 1e-12 * step)
        cuts.push_back(corners[i]);
    }
    if (cuts.size() == 1 || k + 1 >= samples) continue;  // on a sample: the rates cover it
    cuts.push_back(b);
    if (h.mean.size() == 0) {
      h.mean = Eigen::MatrixXd::Constant(3, samples - 1, std::numeric_limits<double>::quiet_NaN());
    }
    double mean = 0.0;
    for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
      mean += gauss_mean(m_x, cuts[j], cuts[j + 1]) * (cuts[j + 1] - cuts[j]) / step;
    }
    h.mean(half_car::kMx, k) = mean;
  }
  return h;
}

}  // namespace hisnet::runtime
