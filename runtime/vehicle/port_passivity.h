#pragma once
/// \file
/// Passivity and reciprocity of a pipeline's port impedance Z(s) on the imaginary axis
/// (docs/MODEL.md §3.7): a passive R/I/C network has Re Z(j omega) >= 0 (its Hermitian part is
/// positive semi-definite: it absorbs power at every frequency), a reciprocal one Z = Z^T.

#include <complex>
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "runtime/vehicle/port_operator.h"

namespace hisnet::runtime {

/// What assess_port_impedance found over its frequency grid.
struct PortPassivityReport {
  /// Smallest eigenvalue of the Hermitian part (Z + Z^H)/2 (= Re Z for a symmetric Z), Pa s/m^3.
  double min_eigenvalue = 0.0;
  /// The same divided by max |Z_ij| at that frequency: the scale-free figure to test.
  double min_relative_eigenvalue = 0.0;
  /// Frequency (rad/s) of min_relative_eigenvalue.
  double omega_at_min = 0.0;
  /// Largest max |Z_ij - Z_ji| / max |Z_ij| over the grid.
  double max_relative_asymmetry = 0.0;
  /// min_relative_eigenvalue >= -tolerance.
  bool passive(double tolerance = 1e-9) const { return min_relative_eigenvalue >= -tolerance; }
  /// max_relative_asymmetry <= tolerance.
  bool reciprocal(double tolerance = 1e-9) const { return max_relative_asymmetry <= tolerance; }
};

/// omegas: n values log-spaced over [lo, hi] (rad/s), n >= 2, 0 < lo < hi.
std::vector<double> log_omega_grid(double lo, double hi, int n);

/// Z(j omega) from `impedance(omega)` (square, any size) at every omega of the grid. Throws
/// std::invalid_argument for an empty grid or a matrix that is not square.
PortPassivityReport assess_port_impedance(
    const std::function<Eigen::MatrixXcd(double omega)>& impedance,
    const std::vector<double>& omegas);

/// The same for a port operator: Z(j omega) = H(j omega) / (j omega) (omegas > 0).
PortPassivityReport assess_port_operator(const PortOperator& h, const std::vector<double>& omegas);

}  // namespace hisnet::runtime
