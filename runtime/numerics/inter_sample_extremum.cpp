#include "runtime/numerics/inter_sample_extremum.h"

namespace hisnet::runtime {

namespace {

// p(tau) = y0 + v0 tau + c2 tau^2 + c3 tau^3 + c4 tau^4 + c5 tau^5 on tau in [0, 1], matching
// value, slope and curvature (in tau) at both ends.
struct Quintic {
  double y0, v0, c2, c3, c4, c5;

  Quintic(const Jet& a, const Jet& b, double h) {
    const double a0 = h * h * a.ddy, v1 = h * b.dy, a1 = h * h * b.ddy;
    y0 = a.y;
    v0 = h * a.dy;
    const double P = b.y - (a.y + v0 + 0.5 * a0), V = v1 - (v0 + a0), A = a1 - a0;
    c2 = 0.5 * a0;
    c3 = 10.0 * P - 4.0 * V + 0.5 * A;
    c4 = -15.0 * P + 7.0 * V - A;
    c5 = 6.0 * P - 3.0 * V + 0.5 * A;
  }
  double value(double t) const { return y0 + t * (v0 + t * (c2 + t * (c3 + t * (c4 + t * c5)))); }
  double slope(double t) const {
    return v0 + t * (2.0 * c2 + t * (3.0 * c3 + t * (4.0 * c4 + t * 5.0 * c5)));
  }
  double stationary_point() const {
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
    return 0.5 * (lo + hi);
  }
};

}  // namespace

double hermite_extremum(const Jet& a, const Jet& b, double h) {
  const Quintic q(a, b, h);
  return q.value(q.stationary_point());
}

double hermite_stationary_point(const Jet& a, const Jet& b, double h) {
  return Quintic(a, b, h).stationary_point();
}

double hermite_value(const Jet& a, const Jet& b, double h, double tau) {
  return Quintic(a, b, h).value(tau);
}

}  // namespace hisnet::runtime
