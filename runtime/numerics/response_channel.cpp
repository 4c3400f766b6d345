#include "runtime/numerics/response_channel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "runtime/errors.h"
#include "runtime/numerics/inter_sample_extremum.h"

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
  ch.du_left.resize(N);
  ch.ddu.assign(N, 0.0);
  ch.ddu_left.assign(N, 0.0);
  ch.dddu.assign(N, 0.0);
  ch.dddu_left.assign(N, 0.0);
  ch.coeffs.assign((N > 0 ? N - 1 : 0) * p, 0.0);
  const double h = history.step, h2 = h * h;
  for (std::size_t k = 0; k < N; ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    ch.u[k] = history.u(input, kk);
    ch.du[k] = history.du(input, kk);
    ch.du_left[k] = history.rate_left(input, kk);
    if (k + 1 < N) {
      double* c = &ch.coeffs[k * p];
      hold_coefficients(hold, h, history.u(input, kk), history.du(input, kk),
                        history.u(input, kk + 1), history.rate_left(input, kk + 1), c);
      if (const double mean = history.step_mean(input, kk); !std::isnan(mean)) {
        constrain_hold_mean(hold, h, history.du(input, kk), history.u(input, kk + 1), mean, c);
      }
      if (p == 4) {  // the cubic's second and third derivatives at both ends of step k
        ch.ddu[k] = 2.0 * c[2] / h2;
        ch.ddu_left[k + 1] = (2.0 * c[2] + 6.0 * c[3]) / h2;
        ch.dddu[k] = ch.dddu_left[k + 1] = 6.0 * c[3] / (h2 * h);
      }
    }
  }
  ch.first_active = ch.num_samples;
  for (std::size_t k = 0; k < N; ++k) {
    bool active = ch.u[k] != 0.0 || ch.du[k] != 0.0 || ch.du_left[k] != 0.0;
    for (std::size_t j = 0; k + 1 < N && j < p; ++j) active = active || ch.coeffs[k * p + j] != 0.0;
    if (active) {
      ch.first_active = static_cast<Eigen::Index>(k);
      break;
    }
  }
  return ch;
}

ChannelOutput make_channel_output(const StateSpace& ss, Eigen::Index output, Eigen::Index input) {
  if (output < 0 || output >= ss.C.rows() || input < 0 || input >= ss.B.cols()) {
    throw ModelError("make_channel_output: output row or input column out of range");
  }
  ChannelOutput out;
  out.c = ss.C.row(output);
  out.d = ss.D(output, input);
  out.d1 = ss.D1(output, input);
  out.c_a = out.c * ss.A;
  out.c_b = out.c.dot(ss.B.col(input));
  out.c_aa = out.c_a * ss.A;
  out.c_ab = out.c_a.dot(ss.B.col(input));
  return out;
}

void ChannelWorkspace::reserve(Eigen::Index num_states) {
  const auto n = static_cast<std::size_t>(num_states);
  if (x.size() < n) {
    x.resize(n);
    next.resize(n);
    prev.resize(n);
    c.resize(n);
    c_a.resize(n);
    c_aa.resize(n);
  }
}

namespace {

// Everything the kernel reads, gathered once per run.
struct KernelData {
  const double* phi;
  const double* const* gamma;
  const ChannelOutput* out;
  const double *c, *c_a, *c_aa;  // workspace copies of the output rows
  const ChannelInput* in;
};

// The jet of y at sample k from the state s there, on the given side of the sample.
Jet jet_at(const KernelData& kd, int n, const double* s, std::size_t k, bool left) {
  const ChannelOutput& o = *kd.out;
  const ChannelInput& in = *kd.in;
  double cx = 0.0, cax = 0.0, caax = 0.0;
  for (int i = 0; i < n; ++i) {
    cx += kd.c[i] * s[i];
    cax += kd.c_a[i] * s[i];
    caax += kd.c_aa[i] * s[i];
  }
  const double u = in.u[k];
  const double du = left ? in.du_left[k] : in.du[k];
  const double ddu = left ? in.ddu_left[k] : in.ddu[k];
  const double dddu = left ? in.dddu_left[k] : in.dddu[k];
  return {cx + o.d * u + o.d1 * du, cax + o.c_b * u + o.d * du + o.d1 * ddu,
          caax + o.c_ab * u + o.c_b * du + o.d * ddu + o.d1 * dddu};
}

// The step kernel; N > 0 fixes the state count at compile time (unrolled), N = 0 is generic.
template <int N, int P>
ChannelResult run_kernel(int n_runtime, const KernelData& kd, double* x, double* next,
                         double* prev) {
  const int n = N > 0 ? N : n_runtime;
  const ChannelInput& in = *kd.in;
  const ChannelOutput& o = *kd.out;
  const double *c = kd.c, *c_a = kd.c_a;
  const Eigen::Index K = in.num_samples;
  double peak = 0.0, sumsq = 0.0, hi = 0.0, lo = 0.0;  // y = 0 before the first active sample
  double m_prev = 0.0;                                 // y'(t_{k-1}+)
  Eigen::Index peak_index = 0;
  auto note = [&](double y, Eigen::Index k) {
    hi = std::max(hi, y);
    lo = std::min(lo, y);
    if (std::abs(y) > peak) {
      peak = std::abs(y);
      peak_index = k;
    }
  };
  for (int i = 0; i < n; ++i) x[i] = 0.0;
  for (Eigen::Index k = in.first_active; k < K; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    double cx = 0.0, slope = o.c_b * in.u[kk];
    for (int i = 0; i < n; ++i) {
      cx += c[i] * x[i];
      slope += c_a[i] * x[i];
    }
    const double y = cx + o.d * in.u[kk] + o.d1 * in.du[kk];
    const double y_left = cx + o.d * in.u[kk] + o.d1 * in.du_left[kk];
    const double m = slope + o.d * in.du[kk] + o.d1 * in.ddu[kk];
    const double m_left = slope + o.d * in.du_left[kk] + o.d1 * in.ddu_left[kk];
    sumsq += y * y;
    note(y, k);
    if (y_left != y) note(y_left, k);
    if (k > in.first_active && has_interior_extremum({0.0, m_prev, 0.0}, {0.0, m_left, 0.0})) {
      // A stationary point inside step k-1: refine with the jets at both ends (rare).
      const Jet a = jet_at(kd, n, prev, kk - 1, false), b = jet_at(kd, n, x, kk, true);
      note(hermite_extremum(a, b, in.step), k - 1);
    }
    m_prev = m;
    if (k + 1 == K) break;
    const double* g = in.coeffs.data() + k * P;
    bool input_is_zero = true;  // e.g. after the bump: free response only
    for (int j = 0; j < P; ++j) input_is_zero = input_is_zero && g[j] == 0.0;
    if (input_is_zero) {
      for (int i = 0; i < n; ++i) next[i] = 0.0;
    } else {
      for (int i = 0; i < n; ++i) {
        double acc = 0.0;
        for (int j = 0; j < P; ++j) acc += kd.gamma[j][i] * g[j];
        next[i] = acc;
      }
    }
    for (int j = 0; j < n; ++j) {
      const double xj = x[j];
      const double* col = kd.phi + static_cast<std::ptrdiff_t>(j) * n;
      for (int i = 0; i < n; ++i) next[i] += col[i] * xj;
    }
    std::swap(prev, x);  // prev = x_k; x is scratch
    std::swap(x, next);  // x = x_{k+1}; next is scratch
  }
  ChannelResult r;
  r.max = hi;
  r.min = lo;
  r.peak_abs = peak;
  r.rms = K > 0 ? std::sqrt(sumsq / static_cast<double>(K)) : 0.0;
  r.peak_index = peak_index;
  bool finite = std::isfinite(sumsq) && std::isfinite(hi) && std::isfinite(lo);
  for (int i = 0; i < n; ++i) finite = finite && std::isfinite(x[i]);
  r.finite = finite;
  return r;
}

template <int P>
ChannelResult dispatch(int n, const KernelData& kd, double* x, double* next, double* prev) {
  switch (n) {
#define HISNET_CHANNEL_CASE(NN) \
  case NN:                      \
    return run_kernel<NN, P>(n, kd, x, next, prev);
    HISNET_CHANNEL_CASE(8)
    HISNET_CHANNEL_CASE(9)
    HISNET_CHANNEL_CASE(10)
    HISNET_CHANNEL_CASE(11)
    HISNET_CHANNEL_CASE(12)
#undef HISNET_CHANNEL_CASE
    default:
      return run_kernel<0, P>(n, kd, x, next, prev);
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
  if (output.c.size() != n || output.c_a.size() != n || output.c_aa.size() != n || column < 0 ||
      column >= disc.Gamma[0].cols()) {
    throw ModelError(
        "run_channel: output row (c, c A, c A^2) or input column does not match the model (use "
        "make_channel_output)");
  }
  workspace.reserve(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    workspace.c[k] = output.c(i);
    workspace.c_a[k] = output.c_a(i);
    workspace.c_aa[k] = output.c_aa(i);
  }
  const double* gamma[4] = {nullptr, nullptr, nullptr, nullptr};
  for (int j = 0; j < p; ++j) gamma[j] = disc.Gamma[static_cast<std::size_t>(j)].col(column).data();
  const KernelData kd{
      disc.Phi.data(),       gamma, &output, workspace.c.data(), workspace.c_a.data(),
      workspace.c_aa.data(), &input};
  const int ni = static_cast<int>(n);
  double *x = workspace.x.data(), *next = workspace.next.data(), *prev = workspace.prev.data();
  return p == 2 ? dispatch<2>(ni, kd, x, next, prev) : dispatch<4>(ni, kd, x, next, prev);
}

}  // namespace hisnet::runtime
