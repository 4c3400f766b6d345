#include "runtime/numerics/sensitivity_channel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "runtime/errors.h"
#include "runtime/numerics/inter_sample_extremum.h"

namespace hisnet::runtime {

SensitivityChannelOutput make_sensitivity_channel_output(
    const StateSpace& ss, const std::vector<StateSpaceDerivative>& derivatives, Eigen::Index output,
    Eigen::Index input) {
  validate_state_space_derivatives(ss, derivatives);
  SensitivityChannelOutput out;
  out.nominal = make_channel_output(ss, output, input);
  const Eigen::Index n = ss.num_states(), m = ss.num_inputs();
  // The augmented system's output row (docs/MODEL.md §10.1), built once per parameter; only
  // its first n columns differ from the nominal row.
  StateSpace aug;
  aug.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  aug.A.topLeftCorner(n, n) = ss.A;
  aug.A.bottomRightCorner(n, n) = ss.A;
  aug.B.resize(2 * n, m);
  aug.B.topRows(n) = ss.B;
  aug.C.resize(1, 2 * n);
  aug.C.rightCols(n) = ss.C.row(output);
  for (const StateSpaceDerivative& d : derivatives) {
    aug.A.bottomLeftCorner(n, n) = d.A;
    aug.B.bottomRows(n) = d.B;
    aug.C.leftCols(n) = d.C.row(output);
    aug.D = d.D.row(output);
    aug.D1 = d.D1.row(output);
    ChannelOutput row = make_channel_output(aug, 0, input);
    row.c = row.c.head(n).eval();
    row.c_a = row.c_a.head(n).eval();
    row.c_aa = row.c_aa.head(n).eval();
    out.sensitivity.push_back(std::move(row));
  }
  return out;
}

void SensitivityWorkspace::reserve(Eigen::Index num_states, Eigen::Index num_parameters,
                                   int hold_coefficients) {
  const auto size = static_cast<std::size_t>((1 + num_parameters) * num_states);
  if (x.size() < size) {
    x.resize(size);
    next.resize(size);
    prev.resize(size);
  }
  gamma.resize(static_cast<std::size_t>((1 + num_parameters) * hold_coefficients));
  dphi.resize(static_cast<std::size_t>(num_parameters));
}

namespace {

struct KernelData {
  int np;
  const double* phi;
  const double* const* dphi;   // np
  const double* const* gamma;  // gamma[v * P + j]: v = 0 nominal, v = i + 1 parameter i
  const SensitivityChannelOutput* out;
  const ChannelInput* in;
};

// The jet of o's output on the given side of sample k: o's rows act on s; when base is given
// (a sensitivity output), base's rows also act on si (the parameter's state sensitivity).
Jet jet_of(const ChannelOutput& o, const double* s, const ChannelOutput* base, const double* si,
           int n, const ChannelInput& in, std::size_t k, bool left) {
  double cx = 0.0, cax = 0.0, caax = 0.0;
  for (int j = 0; j < n; ++j) {
    cx += o.c(j) * s[j];
    cax += o.c_a(j) * s[j];
    caax += o.c_aa(j) * s[j];
  }
  if (base != nullptr) {
    for (int j = 0; j < n; ++j) {
      cx += base->c(j) * si[j];
      cax += base->c_a(j) * si[j];
      caax += base->c_aa(j) * si[j];
    }
  }
  const double u = in.u[k];
  const double du = left ? in.du_left[k] : in.du[k];
  const double ddu = left ? in.ddu_left[k] : in.ddu[k];
  const double dddu = left ? in.dddu_left[k] : in.dddu[k];
  return {cx + o.d * u + o.d1 * du, cax + o.c_b * u + o.d * du + o.d1 * ddu,
          caax + o.c_ab * u + o.c_b * du + o.d * ddu + o.d1 * dddu};
}

// y_i on the given side of sample k from the state x (x_i at x + (i + 1) n).
double sensitivity_value(const KernelData& kd, int n, std::size_t i, const double* x, std::size_t k,
                         bool left) {
  const ChannelOutput& o = kd.out->sensitivity[i];
  const double* c = kd.out->nominal.c.data();
  const double* xi = x + static_cast<std::ptrdiff_t>(i + 1) * n;
  double acc = 0.0;
  for (int j = 0; j < n; ++j) acc += o.c(j) * x[j] + c[j] * xi[j];
  return acc + o.d * kd.in->u[k] + o.d1 * (left ? kd.in->du_left[k] : kd.in->du[k]);
}

struct Tracked {
  double value = 0.0;  // y = 0 before the first active sample
  ExtremumLocation at;
  double* grad;  // np entries
};

template <int N, int P>
SensitivityChannelResult run_kernel(int n_runtime, const KernelData& kd, double* x, double* next,
                                    double* prev, SensitivityWorkspace& ws, bool with_rms) {
  const int n = N > 0 ? N : n_runtime;
  const int np = kd.np;
  const auto unp = static_cast<std::size_t>(np);
  const int width = (1 + np) * n;
  const ChannelInput& in = *kd.in;
  const ChannelOutput& o = kd.out->nominal;
  const double *c = o.c.data(), *c_a = o.c_a.data();
  const Eigen::Index K = in.num_samples;
  ws.d_max.setZero(np);
  ws.d_min.setZero(np);
  ws.d_sumsq.setZero(np);
  Tracked hi{0.0, {}, ws.d_max.data()}, lo{0.0, {}, ws.d_min.data()};
  double peak = 0.0, sumsq = 0.0, m_prev = 0.0;
  Eigen::Index peak_index = 0;
  // A sample's one-sided limit y as a candidate: on improvement, the gradient is y_i there.
  auto note_sample = [&](double y, std::size_t k, bool left) {
    const auto kind = left ? ExtremumLocation::kSampleLeft : ExtremumLocation::kSampleRight;
    for (Tracked* t : {&hi, &lo}) {
      if (t == &hi ? y > t->value : y < t->value) {
        t->value = y;
        t->at = {kind, static_cast<Eigen::Index>(k), 0.0};
        for (std::size_t i = 0; i < unp; ++i) t->grad[i] = sensitivity_value(kd, n, i, x, k, left);
      }
    }
    if (std::abs(y) > peak) {
      peak = std::abs(y);
      peak_index = static_cast<Eigen::Index>(k);
    }
  };
  for (int i = 0; i < width; ++i) x[i] = 0.0;
  for (Eigen::Index k = in.first_active; k < K; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    // The nominal output, in run_channel's arithmetic (the same values to rounding).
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
    if (with_rms) {
      for (std::size_t i = 0; i < unp; ++i) {
        ws.d_sumsq[static_cast<Eigen::Index>(i)] +=
            2.0 * y * sensitivity_value(kd, n, i, x, kk, false);
      }
    }
    note_sample(y, kk, false);
    if (y_left != y) note_sample(y_left, kk, true);
    if (k > in.first_active && has_interior_extremum({0.0, m_prev, 0.0}, {0.0, m_left, 0.0})) {
      // A stationary point t* inside step k-1 (docs/MODEL.md §5.4); y_i's interpolant at t*.
      const Jet a = jet_of(o, prev, nullptr, nullptr, n, in, kk - 1, false);
      const Jet b = jet_of(o, x, nullptr, nullptr, n, in, kk, true);
      const double tau = hermite_stationary_point(a, b, in.step);
      const double v = hermite_value(a, b, in.step, tau);
      for (Tracked* t : {&hi, &lo}) {
        if (t == &hi ? v > t->value : v < t->value) {
          t->value = v;
          t->at = {ExtremumLocation::kInterSample, k - 1, tau};
          for (std::size_t i = 0; i < unp; ++i) {
            const ChannelOutput& oi = kd.out->sensitivity[i];
            const std::ptrdiff_t off = static_cast<std::ptrdiff_t>(i + 1) * n;
            const Jet ai = jet_of(oi, prev, &o, prev + off, n, in, kk - 1, false);
            const Jet bi = jet_of(oi, x, &o, x + off, n, in, kk, true);
            t->grad[i] = hermite_value(ai, bi, in.step, tau);
          }
        }
      }
      if (std::abs(v) > peak) {
        peak = std::abs(v);
        peak_index = k - 1;
      }
    }
    m_prev = m;
    if (k + 1 == K) break;
    // x_{k+1} = Phi x + Gamma c, x_i,{k+1} = Phi x_i + dPhi_i x + dGamma_i c.
    const double* g = in.coeffs.data() + k * P;
    bool input_is_zero = true;
    for (int j = 0; j < P; ++j) input_is_zero = input_is_zero && g[j] == 0.0;
    if (input_is_zero) {
      for (int i = 0; i < width; ++i) next[i] = 0.0;
    } else {
      for (int v = 0; v <= np; ++v) {
        double* nv = next + static_cast<std::ptrdiff_t>(v) * n;
        const double* const* gv = kd.gamma + static_cast<std::ptrdiff_t>(v) * P;
        for (int i = 0; i < n; ++i) {
          double acc = 0.0;
          for (int j = 0; j < P; ++j) acc += gv[j][i] * g[j];
          nv[i] = acc;
        }
      }
    }
    for (int j = 0; j < n; ++j) {
      const double* col = kd.phi + static_cast<std::ptrdiff_t>(j) * n;
      for (int v = 0; v <= np; ++v) {
        const double xj = x[v * n + j];
        double* nv = next + static_cast<std::ptrdiff_t>(v) * n;
        for (int i = 0; i < n; ++i) nv[i] += col[i] * xj;
      }
    }
    for (int v = 1; v <= np; ++v) {
      double* nv = next + static_cast<std::ptrdiff_t>(v) * n;
      const double* dphi = kd.dphi[v - 1];
      for (int j = 0; j < n; ++j) {
        const double xj = x[j];
        const double* col = dphi + static_cast<std::ptrdiff_t>(j) * n;
        for (int i = 0; i < n; ++i) nv[i] += col[i] * xj;
      }
    }
    std::swap(prev, x);
    std::swap(x, next);
  }
  SensitivityChannelResult r;
  r.value.max = hi.value;
  r.value.min = lo.value;
  r.value.peak_abs = peak;
  r.value.rms = K > 0 ? std::sqrt(sumsq / static_cast<double>(K)) : 0.0;
  r.value.peak_index = peak_index;
  r.d_max = ws.d_max;
  r.d_min = ws.d_min;
  r.at_max = hi.at;
  r.at_min = lo.at;
  if (with_rms) {
    // rms = sqrt(S / K): d rms = dS / (2 K rms).
    r.d_rms = r.value.rms > 0.0
                  ? Eigen::VectorXd(ws.d_sumsq / (2.0 * static_cast<double>(K) * r.value.rms))
                  : Eigen::VectorXd::Zero(np);
  }
  bool finite = std::isfinite(sumsq) && std::isfinite(hi.value) && std::isfinite(lo.value) &&
                r.d_max.allFinite() && r.d_min.allFinite() && r.d_rms.allFinite();
  for (int i = 0; i < width; ++i) finite = finite && std::isfinite(x[i]);
  r.value.finite = finite;
  return r;
}

template <int P>
SensitivityChannelResult dispatch(int n, const KernelData& kd, double* x, double* next,
                                  double* prev, SensitivityWorkspace& ws, bool with_rms) {
  switch (n) {
#define HISNET_SENSITIVITY_CASE(NN) \
  case NN:                          \
    return run_kernel<NN, P>(n, kd, x, next, prev, ws, with_rms);
    HISNET_SENSITIVITY_CASE(8)
    HISNET_SENSITIVITY_CASE(9)
    HISNET_SENSITIVITY_CASE(10)
    HISNET_SENSITIVITY_CASE(11)
    HISNET_SENSITIVITY_CASE(12)
#undef HISNET_SENSITIVITY_CASE
    default:
      return run_kernel<0, P>(n, kd, x, next, prev, ws, with_rms);
  }
}

}  // namespace

void check_sensitivity_channel_arguments(const SensitivityDiscretisation& disc, Eigen::Index column,
                                         const SensitivityChannelOutput& output,
                                         const ChannelInput& input, const char* caller) {
  const Discretisation& nom = disc.nominal;
  const Eigen::Index n = nom.Phi.rows(), np = disc.num_parameters();
  if (nom.hold != input.hold || std::abs(nom.step - input.step) > 1e-12 * input.step) {
    throw ModelError(std::string(caller) +
                     ": discretisation and channel input differ in step or hold");
  }
  const ChannelOutput& o = output.nominal;
  bool rows_match = o.c.size() == n && o.c_a.size() == n && o.c_aa.size() == n &&
                    static_cast<Eigen::Index>(output.sensitivity.size()) == np;
  for (const ChannelOutput& s : output.sensitivity) {
    rows_match = rows_match && s.c.size() == n && s.c_a.size() == n && s.c_aa.size() == n;
  }
  if (!rows_match || column < 0 || column >= nom.Gamma[0].cols()) {
    throw ModelError(std::string(caller) +
                     ": output rows, parameter count or input column do not match the "
                     "discretisation (use make_sensitivity_channel_output)");
  }
}

SensitivityChannelResult run_channel_with_sensitivities(const SensitivityDiscretisation& disc,
                                                        Eigen::Index column,
                                                        const SensitivityChannelOutput& output,
                                                        const ChannelInput& input,
                                                        SensitivityWorkspace& workspace,
                                                        bool with_rms_gradient) {
  const Discretisation& nom = disc.nominal;
  const Eigen::Index n = nom.Phi.rows(), np = disc.num_parameters();
  const int p = hold_coefficient_count(nom.hold);
  check_sensitivity_channel_arguments(disc, column, output, input,
                                      "run_channel_with_sensitivities");
  workspace.reserve(n, np, p);
  std::vector<const double*>& gamma = workspace.gamma;
  for (int j = 0; j < p; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    gamma[jj] = nom.Gamma[jj].col(column).data();
    for (std::size_t i = 0; i < static_cast<std::size_t>(np); ++i) {
      gamma[(i + 1) * static_cast<std::size_t>(p) + jj] = disc.dGamma[i][jj].col(column).data();
    }
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(np); ++i) {
    workspace.dphi[i] = disc.dPhi[i].data();
  }
  const KernelData kd{static_cast<int>(np), nom.Phi.data(), workspace.dphi.data(),
                      gamma.data(),         &output,        &input};
  const int ni = static_cast<int>(n);
  double *x = workspace.x.data(), *next = workspace.next.data(), *prev = workspace.prev.data();
  return p == 2 ? dispatch<2>(ni, kd, x, next, prev, workspace, with_rms_gradient)
                : dispatch<4>(ni, kd, x, next, prev, workspace, with_rms_gradient);
}

}  // namespace hisnet::runtime
