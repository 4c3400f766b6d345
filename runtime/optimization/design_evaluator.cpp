#include "runtime/optimization/design_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "runtime/discretisation.h"
#include "runtime/errors.h"
#include "runtime/half_car_model.h"
#include "runtime/load_cases/bump.h"
#include "runtime/load_cases/fishhook.h"

namespace hisnet::optimization {

using runtime::ChannelInput;
using runtime::ChannelOutput;
using runtime::ChannelWorkspace;
using runtime::Discretisation;

namespace {

// x_{k+1} = Phi x_k + sum_j Gamma_j c_{j,k}, y_k = c x_k + d u_k + d1 u'_k from x = 0. N > 0
// fixes the state count at compile time (the common sizes), N = 0 is generic.
template <int N, int P>
SignedChannelResult kernel(int n_runtime, const double* phi, const double* const* gamma,
                           const double* c, double d, double d1, const ChannelInput& in, double* x,
                           double* next) {
  const int n = N > 0 ? N : n_runtime;
  const Eigen::Index K = in.num_samples;
  double hi = 0.0, lo = 0.0, sumsq = 0.0;  // y = 0 before the first active sample
  for (int i = 0; i < n; ++i) x[i] = 0.0;
  for (Eigen::Index k = in.first_active; k < K; ++k) {
    double y = d * in.u[static_cast<std::size_t>(k)] + d1 * in.du[static_cast<std::size_t>(k)];
    for (int i = 0; i < n; ++i) y += c[i] * x[i];
    sumsq += y * y;
    hi = std::max(hi, y);
    lo = std::min(lo, y);
    if (k + 1 == K) break;
    const double* g = in.coeffs.data() + k * P;
    for (int i = 0; i < n; ++i) {
      double acc = 0.0;
      for (int j = 0; j < P; ++j) acc += gamma[j][i] * g[j];
      next[i] = acc;
    }
    for (int j = 0; j < n; ++j) {
      const double xj = x[j];
      const double* col = phi + static_cast<std::ptrdiff_t>(j) * n;
      for (int i = 0; i < n; ++i) next[i] += col[i] * xj;
    }
    for (int i = 0; i < n; ++i) x[i] = next[i];
  }
  SignedChannelResult r;
  r.max = hi;
  r.min = lo;
  r.peak_abs = std::max(hi, -lo);
  r.rms = K > 0 ? std::sqrt(sumsq / static_cast<double>(K)) : 0.0;
  r.finite = std::isfinite(sumsq) && std::isfinite(hi) && std::isfinite(lo);
  for (int i = 0; i < n; ++i) r.finite = r.finite && std::isfinite(x[i]);
  return r;
}

template <int P>
SignedChannelResult dispatch(int n, const double* phi, const double* const* gamma, const double* c,
                             double d, double d1, const ChannelInput& in, double* x, double* next) {
  switch (n) {
    case 8:
      return kernel<8, P>(n, phi, gamma, c, d, d1, in, x, next);
    case 9:
      return kernel<9, P>(n, phi, gamma, c, d, d1, in, x, next);
    case 10:
      return kernel<10, P>(n, phi, gamma, c, d, d1, in, x, next);
    case 11:
      return kernel<11, P>(n, phi, gamma, c, d, d1, in, x, next);
    case 12:
      return kernel<12, P>(n, phi, gamma, c, d, d1, in, x, next);
    default:
      return kernel<0, P>(n, phi, gamma, c, d, d1, in, x, next);
  }
}

}  // namespace

SignedChannelResult run_signed_channel(const Discretisation& disc, Eigen::Index column,
                                       const ChannelOutput& output, const ChannelInput& input,
                                       ChannelWorkspace& workspace) {
  const Eigen::Index n = disc.Phi.rows();
  const int p = runtime::hold_coefficient_count(disc.hold);
  if (disc.hold != input.hold || std::abs(disc.step - input.step) > 1e-12 * input.step) {
    throw runtime::ModelError(
        "run_signed_channel: discretisation and channel input differ in step or hold");
  }
  if (output.c.size() != n || column < 0 || column >= disc.Gamma[0].cols()) {
    throw runtime::ModelError("run_signed_channel: output row or input column does not match");
  }
  workspace.reserve(n);
  for (Eigen::Index i = 0; i < n; ++i) workspace.c[static_cast<std::size_t>(i)] = output.c(i);
  const double* gamma[4] = {nullptr, nullptr, nullptr, nullptr};
  for (int j = 0; j < p; ++j) {
    gamma[j] = disc.Gamma[static_cast<std::size_t>(j)].col(column).data();
  }
  const int ni = static_cast<int>(n);
  if (p == 2) {
    return dispatch<2>(ni, disc.Phi.data(), gamma, workspace.c.data(), output.d, output.d1, input,
                       workspace.x.data(), workspace.next.data());
  }
  return dispatch<4>(ni, disc.Phi.data(), gamma, workspace.c.data(), output.d, output.d1, input,
                     workspace.x.data(), workspace.next.data());
}

DesignEvaluator::DesignEvaluator(const runtime::VehicleParameters& vehicle,
                                 const runtime::CostOptions& options)
    : options_(options) {
  vehicle.validate();
  options_.bump.validate();
  options_.fishhook.validate();
  if (!(std::isfinite(options_.step) && options_.step > 0 && options_.step <= 0.1)) {
    throw runtime::OptionError("simulation step = " + std::to_string(options_.step) +
                               " s is out of range (0, 0.1]");
  }
  const runtime::Bump bump(options_.bump);
  const runtime::Fishhook fishhook(options_.fishhook);
  const int bump_row = options_.bump.wheel == runtime::Wheel::kLeft ? runtime::half_car::kZrL
                                                                    : runtime::half_car::kZrR;
  bump_input_ =
      runtime::make_channel_input(bump.input_history(options_.step), bump_row, options_.hold);
  roll_input_ = runtime::make_channel_input(fishhook.input_history(vehicle, options_.step),
                                            runtime::half_car::kMx, options_.hold);
}

DesignCost DesignEvaluator::evaluate(const runtime::StateSpace& ss,
                                     ChannelWorkspace& workspace) const {
  namespace hc = runtime::half_car;
  DesignCost out;
  const auto wheel = options_.bump.wheel == runtime::Wheel::kLeft ? hc::kZrL : hc::kZrR;
  const Eigen::Index bump_in = runtime::input_index(ss, hc::kInputNames[wheel]);
  const Eigen::Index roll_in = runtime::input_index(ss, hc::kInputNames[hc::kMx]);
  const Eigen::Index force_out = runtime::output_index(ss, hc::kOutputNames[hc::kFR]);
  const Eigen::Index roll_out = runtime::output_index(ss, hc::kOutputNames[hc::kTheta]);
  std::string why;
  if (!runtime::is_stable(ss, &why)) {
    out.message = "unstable: " + why;
    return out;
  }
  const Discretisation disc =
      runtime::discretise(ss, options_.step, options_.hold, {bump_in, roll_in});
  const ChannelOutput force{ss.C.row(force_out), ss.D(force_out, bump_in),
                            ss.D1(force_out, bump_in)};
  const ChannelOutput roll{ss.C.row(roll_out), ss.D(roll_out, roll_in), ss.D1(roll_out, roll_in)};
  const SignedChannelResult b = run_signed_channel(disc, 0, force, bump_input_, workspace);
  const SignedChannelResult h = run_signed_channel(disc, 1, roll, roll_input_, workspace);
  if (!b.finite || !h.finite) {
    out.message = std::string("non-finite response in the ") +
                  (!b.finite ? "bump (F_R)" : "fishhook (theta)") + " simulation";
    return out;
  }
  out.ok = true;
  out.J = options_.norm == runtime::CostNorm::kPeak ? b.peak_abs : b.rms;
  out.roll_max = h.max;
  out.roll_min = h.min;
  return out;
}

}  // namespace hisnet::optimization
