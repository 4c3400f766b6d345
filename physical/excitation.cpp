#include "physical/excitation.h"

#include <algorithm>
#include <cmath>

#include "runtime/numerics/discretisation.h"

namespace hisnet::physical {

BumpExcitation::BumpExcitation(const runtime::BumpOptions& options) : bump_(options) {}

ExcitationSample BumpExcitation::at(double t, bool left_sided) const {
  ExcitationSample s;
  const double z = bump_.profile(t);
  const double dz = left_sided ? bump_.rate_left(t) : bump_.rate(t);
  if (bump_.options().wheel == runtime::Wheel::kLeft) {
    s.z_rL = z;
    s.dz_rL = dz;
  } else {
    s.z_rR = z;
    s.dz_rR = dz;
  }
  return s;
}

std::vector<double> BumpExcitation::breakpoints() const {
  return {bump_.options().start_time, bump_.end_time()};
}

SampledExcitation::SampledExcitation(std::string name, const runtime::InputHistory& history,
                                     double end_time)
    : name_(std::move(name)), step_(history.step), end_time_(end_time) {
  runtime::validate_input_history(history, 3);
  intervals_ = std::max<Eigen::Index>(history.num_samples() - 1, 1);
  duration_ = static_cast<double>(history.num_samples() - 1) * step_;
  coefficients_.assign(static_cast<std::size_t>(intervals_ * 12), 0.0);
  for (Eigen::Index k = 0; k + 1 < history.num_samples(); ++k)
    for (int r = 0; r < 3; ++r)
      runtime::hold_coefficients(runtime::HoldOrder::kCubicHermite, step_, history.u(r, k),
                                 history.du(r, k), history.u(r, k + 1), history.rate_left(r, k + 1),
                                 &coefficients_[static_cast<std::size_t>((k * 3 + r) * 4)]);
  if (history.num_samples() == 1)
    for (int r = 0; r < 3; ++r) coefficients_[static_cast<std::size_t>(r * 4)] = history.u(r, 0);
}

ExcitationSample SampledExcitation::at(double t, bool left_sided) const {
  const double pos = std::max(t, 0.0) / step_;
  auto k = static_cast<Eigen::Index>(std::floor(pos));
  if (left_sided && k > 0 && pos - static_cast<double>(k) < 1e-9) --k;
  k = std::min(k, intervals_ - 1);
  const double tau = std::min(pos - static_cast<double>(k), 1.0);
  double v[3], dv[3];
  for (int r = 0; r < 3; ++r) {
    const double* c = &coefficients_[static_cast<std::size_t>((k * 3 + r) * 4)];
    v[r] = ((c[3] * tau + c[2]) * tau + c[1]) * tau + c[0];
    dv[r] = ((3.0 * c[3] * tau + 2.0 * c[2]) * tau + c[1]) / step_;
  }
  ExcitationSample s;
  s.z_rL = v[0];
  s.z_rR = v[1];
  s.M_x = v[2];
  s.dz_rL = dv[0];
  s.dz_rR = dv[1];
  return s;
}

FishhookExcitation::FishhookExcitation(const runtime::VehicleParameters& vehicle,
                                       const runtime::FishhookOptions& options, double step)
    : SampledExcitation("fishhook", runtime::Fishhook(options).input_history(vehicle, step),
                        options.duration) {}

namespace {

runtime::InputHistory faded(runtime::InputHistory h, double fade_in) {
  if (fade_in <= 0.0) return h;
  for (Eigen::Index k = 0; k < h.num_samples(); ++k) {
    const double t = static_cast<double>(k) * h.step;
    if (t >= fade_in) break;
    const double w = 0.5 * (1.0 - std::cos(M_PI * t / fade_in));
    const double dw = 0.5 * M_PI / fade_in * std::sin(M_PI * t / fade_in);
    for (int r = 0; r < 2; ++r) {
      h.du(r, k) = w * h.du(r, k) + dw * h.u(r, k);
      if (h.du_left.size() != 0) h.du_left(r, k) = w * h.du_left(r, k) + dw * h.u(r, k);
      h.u(r, k) *= w;
    }
  }
  return h;
}

}  // namespace

RoughRoadExcitation::RoughRoadExcitation(const runtime::RoughRoadOptions& options, double step,
                                         double fade_in)
    : SampledExcitation("rough_road",
                        faded(runtime::RoughRoad(options).input_history(step), fade_in),
                        options.duration) {}

}  // namespace hisnet::physical
