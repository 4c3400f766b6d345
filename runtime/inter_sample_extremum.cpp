#include "runtime/inter_sample_extremum.h"

namespace hisnet::runtime {

double hermite_extremum(const Jet& a, const Jet& b, double h) {
  // p(tau) = y0 + v0 tau + a0/2 tau^2 + c3 tau^3 + c4 tau^4 + c5 tau^5 on tau in [0, 1], matching
  // value, slope and curvature (in tau) at both ends.
  const double v0 = h * a.dy, a0 = h * h * a.ddy, v1 = h * b.dy, a1 = h * h * b.ddy;
  const double P = b.y - (a.y + v0 + 0.5 * a0), V = v1 - (v0 + a0), A = a1 - a0;
  const double c2 = 0.5 * a0;
  const double c3 = 10.0 * P - 4.0 * V + 0.5 * A;
  const double c4 = -15.0 * P + 7.0 * V - A;
  const double c5 = 6.0 * P - 3.0 * V + 0.5 * A;
  auto slope = [&](double t) {
    return v0 + t * (2.0 * c2 + t * (3.0 * c3 + t * (4.0 * c4 + t * 5.0 * c5)));
  };
  double lo = 0.0, hi = 1.0;
  const bool rising = v0 > 0.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((slope(mid) > 0.0) == rising) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double t = 0.5 * (lo + hi);
  return a.y + t * (v0 + t * (c2 + t * (c3 + t * (c4 + t * c5))));
}

}  // namespace hisnet::runtime
