#include "runtime/vehicle/port_passivity.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "runtime/vehicle/port_split.h"

namespace hisnet::runtime {

std::vector<double> log_omega_grid(double lo, double hi, int n) {
  if (!(lo > 0.0 && hi > lo && n >= 2)) {
    throw std::invalid_argument("log_omega_grid: need 0 < lo < hi and n >= 2");
  }
  std::vector<double> out(static_cast<std::size_t>(n));
  const double step = std::log(hi / lo) / (n - 1);
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = lo * std::exp(step * i);
  return out;
}

PortPassivityReport assess_port_impedance(
    const std::function<Eigen::MatrixXcd(double omega)>& impedance,
    const std::vector<double>& omegas) {
  if (omegas.empty()) throw std::invalid_argument("assess_port_impedance: no frequencies");
  PortPassivityReport report;
  report.min_eigenvalue = std::numeric_limits<double>::infinity();
  report.min_relative_eigenvalue = std::numeric_limits<double>::infinity();
  for (const double w : omegas) {
    const Eigen::MatrixXcd Z = impedance(w);
    if (Z.rows() != Z.cols() || Z.rows() == 0) {
      throw std::invalid_argument("assess_port_impedance: Z is not a non-empty square matrix");
    }
    const double scale = Z.cwiseAbs().maxCoeff();
    const Eigen::MatrixXcd hermitian = 0.5 * (Z + Z.adjoint());
    const double lowest =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(hermitian, Eigen::EigenvaluesOnly)
            .eigenvalues()(0);
    const double relative = scale > 0.0 ? lowest / scale : 0.0;
    report.min_eigenvalue = std::min(report.min_eigenvalue, lowest);
    if (relative < report.min_relative_eigenvalue) {
      report.min_relative_eigenvalue = relative;
      report.omega_at_min = w;
    }
    if (scale > 0.0) {
      const double asym = (Z - Z.transpose()).cwiseAbs().maxCoeff() / scale;
      report.max_relative_asymmetry = std::max(report.max_relative_asymmetry, asym);
    }
  }
  return report;
}

PortPassivityReport assess_port_operator(const PortOperator& h, const std::vector<double>& omegas) {
  return assess_port_impedance(
      [&h](double w) {
        const std::complex<double> s(0.0, w);
        return Eigen::MatrixXcd(evaluate_port_operator(h, s) / s);
      },
      omegas);
}

}  // namespace hisnet::runtime
