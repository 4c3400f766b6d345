#include "tests/runtime/cvode_reference.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace hisnet::runtime::testing {
namespace {

int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  const auto& f = *static_cast<const OdeRhs*>(user_data);
  const auto n = static_cast<Eigen::Index>(N_VGetLength(y));
  const Eigen::Map<const Eigen::VectorXd> ymap(N_VGetArrayPointer(y), n);
  Eigen::VectorXd yv = ymap, dy(n);
  f(t, yv, dy);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), n) = dy;
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE ") + what + " failed: " + std::to_string(flag));
}

}  // namespace

Eigen::MatrixXd cvode_integrate(const OdeRhs& f, const Eigen::VectorXd& y0,
                                std::vector<double> breakpoints,
                                const std::vector<double>& sample_times,
                                const CvodeSettings& settings) {
  const auto n = y0.size();
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  N_Vector y = N_VNew_Serial(n, ctx);
  N_Vector atol = N_VNew_Serial(n, ctx);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) = y0;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(atol), n) = settings.atol;
  void* mem = CVodeCreate(CV_ADAMS, ctx);
  check(CVodeInit(mem, rhs_callback, 0.0, y), "CVodeInit");
  check(CVodeSVtolerances(mem, settings.rtol, atol), "CVodeSVtolerances");
  check(CVodeSetUserData(mem, const_cast<OdeRhs*>(&f)), "CVodeSetUserData");
  SUNMatrix J = SUNDenseMatrix(n, n, ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(y, J, ctx);
  check(CVodeSetLinearSolver(mem, LS, J), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(mem, 10000000), "CVodeSetMaxNumSteps");

  std::sort(breakpoints.begin(), breakpoints.end());
  breakpoints.push_back(sample_times.empty() ? 0.0 : sample_times.back() + 1.0);
  std::size_t next_break = 0;
  while (breakpoints[next_break] <= 0.0) ++next_break;
  check(CVodeSetStopTime(mem, breakpoints[next_break]), "CVodeSetStopTime");

  Eigen::MatrixXd out(n, static_cast<Eigen::Index>(sample_times.size()));
  double t = 0.0;
  for (std::size_t k = 0; k < sample_times.size(); ++k) {
    const double target = sample_times[k];
    while (target > breakpoints[next_break]) {  // cross the breakpoint, then restart
      if (t < breakpoints[next_break]) {
        double reached = t;
        check(CVode(mem, breakpoints[next_break], y, &reached, CV_NORMAL), "CVode");
      }
      t = breakpoints[next_break];
      check(CVodeReInit(mem, t, y), "CVodeReInit");
      ++next_break;
      check(CVodeSetStopTime(mem, breakpoints[next_break]), "CVodeSetStopTime");
    }
    if (target > t) {
      double reached = t;
      check(CVode(mem, target, y, &reached, CV_NORMAL), "CVode");
      t = target;
    }
    out.col(static_cast<Eigen::Index>(k)) =
        Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), n);
  }
  CVodeFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(J);
  N_VDestroy(atol);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return out;
}

}  // namespace hisnet::runtime::testing
