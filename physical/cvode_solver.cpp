#include "physical/cvode_solver.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "physical/errors.h"
#include "runtime/errors.h"
#include "runtime/numerics/validation.h"

namespace hisnet::physical {
namespace {

struct Callback {
  const OdeSystem* system;
  std::string last_error;
};

int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* data) {
  const auto* cb = static_cast<Callback*>(data);
  return cb->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

void error_handler(int, const char* module, const char* function, char* msg, void* data) {
  auto* cb = static_cast<Callback*>(data);
  cb->last_error = std::string(module ? module : "CVODE") + "::" + (function ? function : "?") +
                   ": " + (msg ? msg : "");
}

// RAII owner of every SUNDIALS object of one integration.
struct Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Cvode() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (atol) N_VDestroy(atol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

void SolverOptions::validate() const {
  using runtime::Interval;
  using runtime::OptionError;
  using runtime::require_in_interval;
  require_in_interval<OptionError>("solver.rtol", rtol, Interval{0.0, 0.1, true}, "-");
  require_in_interval<OptionError>("solver.atol_factor", atol_factor, Interval{0.0, 1e3, true},
                                   "-");
  require_in_interval<OptionError>("solver.max_steps", static_cast<double>(max_steps),
                                   Interval{1.0, 1e9}, "-");
  require_in_interval<OptionError>("solver.max_total_steps", static_cast<double>(max_total_steps),
                                   Interval{1.0, 1e12}, "-");
  require_in_interval<OptionError>("solver.max_step", max_step, Interval{0.0, 100.0}, "s");
  require_in_interval<OptionError>("solver.max_order", max_order, Interval{1.0, 5.0}, "-");
  require_in_interval<OptionError>("solver.sample_step", sample_step, Interval{0.0, 1.0, true},
                                   "s");
}

SolverStats integrate(const OdeSystem& system, std::vector<double>& y0, double t_end,
                      const std::vector<double>& breakpoints,
                      const std::function<bool(double, const double*)>& observe,
                      const SolverOptions& options, const std::string& context) {
  options.validate();
  const int n = system.size();
  if (static_cast<int>(y0.size()) != n)
    throw runtime::ModelError(context + ": state has " + std::to_string(y0.size()) +
                              " entries, the model " + std::to_string(n));
  Callback cb{&system, {}};
  Cvode cv;
  auto fail = [&](int flag, const char* what) {
    double t = 0.0;
    if (cv.mem) CVodeGetCurrentTime(cv.mem, &t);
    std::vector<std::pair<std::string, double>> state;
    const auto names = system.state_names();
    const double* data = cv.y ? N_VGetArrayPointer(cv.y) : y0.data();
    for (int i = 0; i < n; ++i) state.emplace_back(names[static_cast<std::size_t>(i)], data[i]);
    const char* name = CVodeGetReturnFlagName(flag);
    std::string flag_name = name ? name : std::to_string(flag);
    std::free(const_cast<char*>(name));  // CVodeGetReturnFlagName mallocs its text
    std::string msg = cb.last_error.empty() ? std::string(what) : cb.last_error;
    throw SolverError(context, t, flag, flag_name, msg, std::move(state));
  };
  auto check = [&](int flag, const char* what) {
    if (flag < 0) fail(flag, what);
  };
  if (SUNContext_Create(nullptr, &cv.ctx) != 0)
    throw SolverError(context, 0.0, -1, "SUNContext_Create", "could not create the context", {});
  cv.y = N_VNew_Serial(n, cv.ctx);
  cv.atol = N_VNew_Serial(n, cv.ctx);
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(cv.y));
  const auto nominal = system.nominal_magnitudes();
  for (int i = 0; i < n; ++i)
    N_VGetArrayPointer(cv.atol)[i] =
        options.rtol * options.atol_factor * nominal[static_cast<std::size_t>(i)];
  cv.mem = CVodeCreate(CV_BDF, cv.ctx);
  check(CVodeSetErrHandlerFn(cv.mem, error_handler, &cb), "CVodeSetErrHandlerFn");
  check(CVodeInit(cv.mem, rhs_callback, 0.0, cv.y), "CVodeInit");
  check(CVodeSVtolerances(cv.mem, options.rtol, cv.atol), "CVodeSVtolerances");
  check(CVodeSetUserData(cv.mem, &cb), "CVodeSetUserData");
  cv.J = SUNDenseMatrix(n, n, cv.ctx);
  cv.LS = SUNLinSol_Dense(cv.y, cv.J, cv.ctx);
  check(CVodeSetLinearSolver(cv.mem, cv.LS, cv.J), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(cv.mem, options.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxOrd(cv.mem, options.max_order), "CVodeSetMaxOrd");
  if (options.max_step > 0.0) check(CVodeSetMaxStep(cv.mem, options.max_step), "CVodeSetMaxStep");

  std::vector<double> cuts;
  for (double b : breakpoints)
    if (b > 0.0 && b < t_end) cuts.push_back(b);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  cuts.push_back(t_end);

  SolverStats stats;
  const double h = options.sample_step;
  const double eps = 1e-9 * std::max(1.0, t_end);
  auto collect = [&] {
    long v = 0;
    CVodeGetNumSteps(cv.mem, &v);
    stats.steps += v;
    CVodeGetNumRhsEvals(cv.mem, &v);
    stats.rhs_evaluations += v;
    CVodeGetNumJacEvals(cv.mem, &v);
    stats.jacobian_evaluations += v;
    CVodeGetNumErrTestFails(cv.mem, &v);
    stats.error_test_failures += v;
    CVodeGetNumNonlinSolvConvFails(cv.mem, &v);
    stats.nonlinear_failures += v;
  };
  if (!observe(0.0, N_VGetArrayPointer(cv.y))) {
    stats.stopped_at = 0.0;
    return stats;
  }
  long k = 1;
  double t = 0.0;
  double begin = 0.0;
  for (std::size_t s = 0; s < cuts.size(); ++s) {
    const double end = cuts[s];
    system.begin_segment(begin, end);
    if (s > 0) check(CVodeReInit(cv.mem, begin, cv.y), "CVodeReInit");
    check(CVodeSetStopTime(cv.mem, end), "CVodeSetStopTime");
    ++stats.segments;
    while (true) {
      double target = static_cast<double>(k) * h;
      const bool sample = target <= end + eps;
      if (!sample) target = end;
      if (target > t) {
        double reached = t;
        check(CVode(cv.mem, std::min(target, end), cv.y, &reached, CV_NORMAL), "CVode");
        t = std::min(target, end);
        long segment_steps = 0;
        CVodeGetNumSteps(cv.mem, &segment_steps);
        if (stats.steps + segment_steps > options.max_total_steps) {
          cb.last_error =
              "more than solver.max_total_steps = " + std::to_string(options.max_total_steps) +
              " internal steps before reaching t = " + std::to_string(t) + " s";
          fail(CV_TOO_MUCH_WORK, "step budget");
        }
      }
      if (sample) {
        const double ts = static_cast<double>(k) * h;
        if (!observe(ts, N_VGetArrayPointer(cv.y))) {
          collect();
          stats.stopped_at = ts;
          std::copy(N_VGetArrayPointer(cv.y), N_VGetArrayPointer(cv.y) + n, y0.begin());
          return stats;
        }
        ++k;
        if (std::abs(target - end) <= eps) break;
      } else {
        break;
      }
    }
    collect();
    begin = end;
  }
  std::copy(N_VGetArrayPointer(cv.y), N_VGetArrayPointer(cv.y) + n, y0.begin());
  return stats;
}

}  // namespace hisnet::physical
