#include "runtime/response_channel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "runtime/errors.h"

namespace hisnet::runtime {

ChannelInput make_channel_input(const InputHistory& history, Eigen::Index input, HoldOrder hold) {
  validate_input_history(history, history.num_inputs());
  if (input < 0 || input >= history.num_inputs()) {
    throw ModelError("make_channel_input: input row out of range");
  }
  ChannelInput ch;
  ch.step = history.step;
  ch.hold = hold;
  ch.num_samples = history.num_samples();
  const auto N = static_cast<std::size_t>(ch.num_samples);
  const auto p = static_cast<std::size_t>(hold_coefficient_count(hold));
  ch.u.resize(N);
  ch.du.resize(N);
  ch.coeffs.assign((N > 0 ? N - 1 : 0) * p, 0.0);
  for (std::size_t k = 0; k < N; ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    ch.u[k] = history.u(input, kk);
    ch.du[k] = history.du(input, kk);
    if (k + 1 < N) {
      hold_coefficients(hold, history.step, history.u(input, kk), history.du(input, kk),
                        history.u(input, kk + 1), history.rate_left(input, kk + 1),
                        &ch.coeffs[k * p]);
    }
  }
  ch.first_active = ch.num_samples;
  for (std::size_t k = 0; k < N; ++k) {
    bool active = ch.u[k] != 0.0 || ch.du[k] != 0.0;
    for (std::size_t j = 0; k + 1 < N && j < p; ++j) active = active || ch.coeffs[k * p + j] != 0.0;
    if (active) {
      ch.first_active = static_cast<Eigen::Index>(k);
      break;
    }
  }
  return ch;
}

void ChannelWorkspace::reserve(Eigen::Index num_states) {
  const auto n = static_cast<std::size_t>(num_states);
  if (x.size() < n) {
    x.resize(n);
    next.resize(n);
    c.resize(n);
  }
}

namespace {

// The step kernel; N > 0 fixes the state count at compile time (unrolled), N = 0 is generic.
template <int N, int P>
ChannelResult run_kernel(int n_runtime, const double* phi, const double* const* gamma,
                         const double* c, double d, double d1, const ChannelInput& in, double* x,
                         double* next) {
  const int n = N > 0 ? N : n_runtime;
  const Eigen::Index K = in.num_samples;
  const double* coeffs = in.coeffs.data();
  const double* u = in.u.data();
  const double* du = in.du.data();
  double peak = 0.0, sumsq = 0.0, hi = 0.0, lo = 0.0;  // y = 0 before the first active sample
  Eigen::Index peak_index = 0;
  for (int i = 0; i < n; ++i) x[i] = 0.0;
  for (Eigen::Index k = in.first_active; k < K; ++k) {
    double y = d * u[k] + d1 * du[k];
    for (int i = 0; i < n; ++i) y += c[i] * x[i];
    sumsq += y * y;
    hi = std::max(hi, y);
    lo = std::min(lo, y);
    if (std::abs(y) > peak) {
      peak = std::abs(y);
      peak_index = k;
    }
    if (k + 1 == K) break;
    const double* g = coeffs + k * P;
    bool input_is_zero = true;  // e.g. after the bump: free response only
    for (int j = 0; j < P; ++j) input_is_zero = input_is_zero && g[j] == 0.0;
    if (input_is_zero) {
      for (int i = 0; i < n; ++i) next[i] = 0.0;
    } else {
      for (int i = 0; i < n; ++i) {
        double acc = 0.0;
        for (int j = 0; j < P; ++j) acc += gamma[j][i] * g[j];
        next[i] = acc;
      }
    }
    for (int j = 0; j < n; ++j) {
      const double xj = x[j];
      const double* col = phi + static_cast<std::ptrdiff_t>(j) * n;
      for (int i = 0; i < n; ++i) next[i] += col[i] * xj;
    }
    for (int i = 0; i < n; ++i) x[i] = next[i];
  }
  ChannelResult r;
  r.max = hi;
  r.min = lo;
  r.peak_abs = peak;
  r.rms = K > 0 ? std::sqrt(sumsq / static_cast<double>(K)) : 0.0;
  r.peak_index = peak_index;
  bool finite = std::isfinite(sumsq);
  for (int i = 0; i < n; ++i) finite = finite && std::isfinite(x[i]);
  r.finite = finite;
  return r;
}

template <int P>
ChannelResult dispatch(int n, const double* phi, const double* const* gamma, const double* c,
                       double d, double d1, const ChannelInput& in, double* x, double* next) {
  switch (n) {
#define HISNET_CHANNEL_CASE(NN) \
  case NN:                      \
    return run_kernel<NN, P>(n, phi, gamma, c, d, d1, in, x, next);
    HISNET_CHANNEL_CASE(8)
    HISNET_CHANNEL_CASE(9)
    HISNET_CHANNEL_CASE(10)
    HISNET_CHANNEL_CASE(11)
    HISNET_CHANNEL_CASE(12)
#undef HISNET_CHANNEL_CASE
    default:
      return run_kernel<0, P>(n, phi, gamma, c, d, d1, in, x, next);
  }
}

}  // namespace

ChannelResult run_channel(const Discretisation& disc, Eigen::Index column,
                          const ChannelOutput& output, const ChannelInput& input,
                          ChannelWorkspace& workspace) {
  const Eigen::Index n = disc.Phi.rows();
  const int p = hold_coefficient_count(disc.hold);
  if (disc.hold != input.hold || std::abs(disc.step - input.step) > 1e-12 * input.step) {
    throw ModelError("run_channel: discretisation and channel input differ in step or hold");
  }
  if (output.c.size() != n || column < 0 || column >= disc.Gamma[0].cols()) {
    throw ModelError("run_channel: output row or input column does not match the model");
  }
  workspace.reserve(n);
  for (Eigen::Index i = 0; i < n; ++i) workspace.c[static_cast<std::size_t>(i)] = output.c(i);
  const double* gamma[4] = {nullptr, nullptr, nullptr, nullptr};
  for (int j = 0; j < p; ++j) gamma[j] = disc.Gamma[static_cast<std::size_t>(j)].col(column).data();
  const int ni = static_cast<int>(n);
  if (p == 2) {
    return dispatch<2>(ni, disc.Phi.data(), gamma, workspace.c.data(), output.d, output.d1, input,
                       workspace.x.data(), workspace.next.data());
  }
  return dispatch<4>(ni, disc.Phi.data(), gamma, workspace.c.data(), output.d, output.d1, input,
                     workspace.x.data(), workspace.next.data());
}

}  // namespace hisnet::runtime
