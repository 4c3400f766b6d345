#pragma once
/// \file
/// The extremum of a response between two samples (docs/MODEL.md §5.4): given y, y' and y'' at
/// both ends of a step (exact from the state space), the quintic Hermite interpolant through
/// them is within O((omega h)^6) of the response, and its stationary point is the refined
/// extremum. Used by the optimiser's channel kernel and by simulate().

namespace hisnet::runtime {

/// y and its first two time derivatives at one end of a step.
struct Jet {
  double y = 0.0, dy = 0.0, ddy = 0.0;
};

/// True when the slope changes sign over the step (a stationary point lies inside).
inline bool has_interior_extremum(const Jet& a, const Jet& b) {
  return (a.dy > 0.0 && b.dy < 0.0) || (a.dy < 0.0 && b.dy > 0.0);
}

/// The interpolant's value at its stationary point inside the step of length h (requires
/// has_interior_extremum(a, b)); found by bisection on the interpolant's slope. Equals
/// hermite_value(a, b, h, hermite_stationary_point(a, b, h)).
double hermite_extremum(const Jet& a, const Jet& b, double h);

/// Where that stationary point lies: tau = (t* - t_a)/h in (0, 1).
double hermite_stationary_point(const Jet& a, const Jet& b, double h);

/// The quintic Hermite interpolant through the jets a (tau = 0) and b (tau = 1) of a step of
/// length h, at tau. Linear in the jets, so the interpolant of a parameter sensitivity y_p
/// through its own jets is the derivative of the interpolant of y (docs/MODEL.md §10.1).
double hermite_value(const Jet& a, const Jet& b, double h, double tau);

}  // namespace hisnet::runtime
