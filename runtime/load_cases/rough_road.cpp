#include "runtime/load_cases/rough_road.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/validation.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

// Uniform phase in [0, 2 pi) from the top 53 bits (portable, unlike std distributions).
double draw_phase(std::mt19937_64& rng) {
  return 2.0 * std::numbers::pi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

RoadClass parse_road_class(std::string_view text) {
  if (text.size() == 1) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    if (c >= 'A' && c <= 'H') return static_cast<RoadClass>(c - 'A');
  }
  throw OptionError(
      "rough_road.class",
      "'" + std::string(text) + "' is not an ISO 8608 class; allowed: A, B, C, D, E, F, G, H");
}

double road_class_psd(RoadClass road_class) {
  // 16e-6 m^3 for class A, times 4 per class (docs/MODEL.md §5.3).
  return 16e-6 * std::pow(4.0, static_cast<int>(road_class));
}

void RoughRoadOptions::validate() const {
  require_in_interval<OptionError>("rough_road.speed", speed, {0.0, 100.0, true}, "m/s");
  require_in_interval<OptionError>("rough_road.duration", duration, {0.0, 1e4, true}, "s");
  require_in_interval<OptionError>("rough_road.n_min", n_min, {0.0, 100.0, true}, "cycle/m");
  require_in_interval<OptionError>("rough_road.n_max", n_max, {n_min, 100.0, true}, "cycle/m");
  require_in_interval<OptionError>("rough_road.n_ref", n_ref, {0.0, 100.0, true}, "cycle/m");
}

RoughRoad::RoughRoad(const RoughRoadOptions& options) : options_(options) {
  options_.validate();
  const double dn = 1.0 / (options_.speed * options_.duration);
  const double G0 = road_class_psd(options_.road_class), n0 = options_.n_ref;
  const auto k_first = static_cast<long>(std::floor(options_.n_min / dn + 0.5));
  const auto k_last = static_cast<long>(std::ceil(options_.n_max / dn - 0.5));
  std::mt19937_64 rng(options_.seed);
  for (long k = std::max(1L, k_first); k <= k_last; ++k) {
    const double n = static_cast<double>(k) * dn;
    const double lo = std::max(n - 0.5 * dn, options_.n_min);
    const double hi = std::min(n + 0.5 * dn, options_.n_max);
    if (!(hi > lo)) continue;
    // int_lo^hi G0 (n/n0)^-2 dn = G0 n0^2 (1/lo - 1/hi) = A^2/2.
    const double mass = G0 * n0 * n0 * (1.0 / lo - 1.0 / hi);
    components_.push_back({n, std::sqrt(2.0 * mass), 0.0, 0.0});
  }
  for (auto& c : components_) c.phase_left = draw_phase(rng);
  for (auto& c : components_) c.phase_right = draw_phase(rng);
}

TrackFilter track_filter(const RoughRoadOptions& options) {
  options.validate();
  constexpr double pi = std::numbers::pi;
  const double v = options.speed, n0 = options.n_ref;
  return {2 * pi * options.n_min * v, 2 * pi * options.n_max * v,
          2 * pi * pi * road_class_psd(options.road_class) * n0 * n0 * v};
}

double RoughRoad::psd(double n) const {
  const double r = n / options_.n_ref;
  return road_class_psd(options_.road_class) / (r * r);
}

double RoughRoad::variance() const {
  double v = 0.0;
  for (const auto& c : components_) v += 0.5 * c.amplitude * c.amplitude;
  return v;
}

double RoughRoad::profile(int track, double t) const {
  double z = 0.0;
  for (const auto& c : components_) {
    const double phase = track == 0 ? c.phase_left : c.phase_right;
    z += c.amplitude * std::cos(2.0 * std::numbers::pi * c.n * options_.speed * t + phase);
  }
  return z;
}

double RoughRoad::rate(int track, double t) const {
  double dz = 0.0;
  for (const auto& c : components_) {
    const double phase = track == 0 ? c.phase_left : c.phase_right;
    const double w = 2.0 * std::numbers::pi * c.n * options_.speed;
    dz -= c.amplitude * w * std::sin(w * t + phase);
  }
  return dz;
}

InputHistory RoughRoad::input_history(double step) const {
  require_in_interval<OptionError>("rough road sample step h", step, {0.0, 1.0, true}, "s");
  const auto samples = static_cast<Eigen::Index>(std::floor(options_.duration / step + 1e-9)) + 1;
  InputHistory h;
  h.step = step;
  h.u = Eigen::MatrixXd::Zero(3, samples);
  h.du = Eigen::MatrixXd::Zero(3, samples);
  // Each component rotates by e^{i w h} per sample; re-seeded from cos/sin every 256 samples so
  // rounding cannot drift.
  constexpr Eigen::Index kResync = 256;
  for (int track = 0; track < 2; ++track) {
    const int row = track == 0 ? half_car::kZrL : half_car::kZrR;
    for (const auto& c : components_) {
      const double phase = track == 0 ? c.phase_left : c.phase_right;
      const double w = 2.0 * std::numbers::pi * c.n * options_.speed;
      const double cw = std::cos(w * step), sw = std::sin(w * step);
      double re = 0.0, im = 0.0;
      for (Eigen::Index k = 0; k < samples; ++k) {
        if (k % kResync == 0) {
          const double angle = w * static_cast<double>(k) * step + phase;
          re = std::cos(angle);
          im = std::sin(angle);
        }
        h.u(row, k) += c.amplitude * re;
        h.du(row, k) -= c.amplitude * w * im;
        const double re_next = re * cw - im * sw;
        im = re * sw + im * cw;
        re = re_next;
      }
    }
  }
  return h;
}

}  // namespace hisnet::runtime
