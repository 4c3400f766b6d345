#include "runtime/load_cases/bump.h"

#include <cmath>
#include <numbers>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {
constexpr double kSnap = 1e-9;  // phase tolerance that puts edges exactly on samples
}

void BumpOptions::validate() const {
  require_in_interval<OptionError>("bump.height", height, {0.0, 0.5, true}, "m");
  require_in_interval<OptionError>("bump.length", length, {0.0, 100.0, true}, "m");
  require_in_interval<OptionError>("bump.speed", speed, {0.0, 100.0, true}, "m/s");
  require_in_interval<OptionError>("bump.start_time", start_time, {0.0, 100.0}, "s");
  // The crossing must end inside the longest window (1000 s): this bounds the speed from below
  // by length / (1000 s - start), and the message names the speed, not the window (a speed of
  // 1e-300 m/s used to be reported as a bad bump.duration).
  const double slowest = length / (1000.0 - start_time);
  require_in_interval<OptionError>("bump.speed", speed, {slowest, 100.0}, "m/s");
  const double end = start_time + length / speed;
  require_in_interval<OptionError>("bump.duration", duration, {end, 1000.0}, "s");
}

Bump::Bump(const BumpOptions& options) : options_(options) { options_.validate(); }

double Bump::end_time() const { return options_.start_time + options_.length / options_.speed; }

double Bump::phase(double t) const {
  double ph = (t - options_.start_time) * options_.speed / options_.length;
  if (std::abs(ph) < kSnap) ph = 0.0;
  if (std::abs(ph - 1.0) < kSnap) ph = 1.0;
  return ph;
}

double Bump::profile(double t) const {
  const double ph = phase(t);
  if (ph <= 0.0 || ph >= 1.0) return 0.0;
  return options_.height * std::sin(std::numbers::pi * ph);
}

double Bump::rate(double t) const {
  const double ph = phase(t);
  if (ph < 0.0 || ph >= 1.0) return 0.0;
  return options_.height * std::numbers::pi * options_.speed / options_.length *
         std::cos(std::numbers::pi * ph);
}

double Bump::rate_left(double t) const {
  const double ph = phase(t);
  if (ph <= 0.0 || ph > 1.0) return 0.0;
  return options_.height * std::numbers::pi * options_.speed / options_.length *
         std::cos(std::numbers::pi * ph);
}

InputHistory Bump::input_history(double step) const {
  require_in_interval<OptionError>("bump sample step h", step, {0.0, 1.0, true}, "s");
  const auto samples = static_cast<Eigen::Index>(std::floor(options_.duration / step + 1e-9)) + 1;
  InputHistory h;
  h.step = step;
  h.u = Eigen::MatrixXd::Zero(3, samples);
  h.du = Eigen::MatrixXd::Zero(3, samples);
  h.du_left = Eigen::MatrixXd::Zero(3, samples);
  const int row = options_.wheel == Wheel::kLeft ? half_car::kZrL : half_car::kZrR;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * step;
    h.u(row, k) = profile(t);
    h.du(row, k) = rate(t);
    h.du_left(row, k) = rate_left(t);
  }
  return h;
}

}  // namespace hisnet::runtime
