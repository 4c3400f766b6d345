#pragma once
/// \file
/// Test-only reference integrator: SUNDIALS CVODE (Adams, dense Newton) at tight tolerances,
/// restarted at every breakpoint of the input so kinks never sit inside a step.

#include <functional>
#include <vector>

#include <Eigen/Dense>

namespace hisnet::runtime::testing {

using OdeRhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot)>;

struct CvodeSettings {
  double rtol = 1e-11;
  Eigen::VectorXd atol;  ///< per component (required)
};

/// y(t_k) for every sample time (ascending, >= 0) of y' = f(t, y), y(0) = y0. Columns are
/// samples. breakpoints: times where f is not smooth; the solver stops and re-initialises there.
Eigen::MatrixXd cvode_integrate(const OdeRhs& f, const Eigen::VectorXd& y0,
                                std::vector<double> breakpoints,
                                const std::vector<double>& sample_times,
                                const CvodeSettings& settings);

}  // namespace hisnet::runtime::testing
