#pragma once
/// \file
/// SUNDIALS 6 CVODE driver for the physical model: variable-order BDF (stiff: chamber and node
/// compressibility give time constants down to ~1e-6 s), modified Newton with a dense direct
/// linear solver and CVODE's difference-quotient dense Jacobian, vector absolute tolerances
/// from each state's nominal magnitude. The window is split at the input's discontinuities
/// (CVodeReInit there); outputs are CVODE's interpolant at every sample time k h.
/// Any CVODE failure becomes a SolverError with the time, the full state and CVODE's message.

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hisnet::physical {

/// An ODE y' = f(t, y).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  /// 0 on success, > 0 for a recoverable failure (CVODE retries with a smaller step).
  virtual int rhs(double t, const double* y, double* ydot) const = 0;
  /// Called before each integration segment [begin, end] (for one-sided inputs).
  virtual void begin_segment(double begin, double end) const = 0;
  virtual std::vector<std::string> state_names() const = 0;
  /// Typical magnitude of each state (SI), for the absolute tolerances.
  virtual std::vector<double> nominal_magnitudes() const = 0;
};

struct SolverOptions {
  double rtol = 1e-4;              ///< relative tolerance, (0, 0.1]
  double atol_factor = 1e-3;       ///< atol_i = rtol · atol_factor · nominal_i, (0, 1e3]
  long max_steps = 50000;          ///< internal steps per output sample (CVODE's mxstep), >= 1
  long max_total_steps = 2000000;  ///< internal steps of the whole run, >= 1
  double max_step = 0.0;           ///< largest internal step (s); 0 = no limit
  int max_order = 5;               ///< BDF order limit, [1, 5]
  double sample_step = 1e-3;       ///< output sample spacing h (s), (0, 1]

  /// Every field (physical/options_json.cpp), for the physical study's config hash.
  nlohmann::ordered_json to_json() const;
  void validate() const;  ///< throws runtime::OptionError
};

struct SolverStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  int segments = 0;
  double stopped_at = -1.0;  ///< time the observer stopped the run (negative: ran to the end)
};

/// Integrates from t = 0, state y (updated in place), to t_end, restarting at the given
/// breakpoints, and calls observe(t, y) at t = 0 and every t = k·sample_step <= t_end. When
/// observe returns false the run ends there (SolverStats::stopped_at). Throws SolverError
/// (context names the run, e.g. "physical benchmark, bump").
SolverStats integrate(const OdeSystem& system, std::vector<double>& y, double t_end,
                      const std::vector<double>& breakpoints,
                      const std::function<bool(double, const double*)>& observe,
                      const SolverOptions& options, const std::string& context);

}  // namespace hisnet::physical
