#include "runtime/numerics/adjoint_channel.h"

#include <cmath>
#include <cstddef>

#include "runtime/errors.h"
#include "runtime/numerics/inter_sample_extremum.h"

namespace hisnet::runtime {

void AdjointWorkspace::reserve(Eigen::Index num_states, Eigen::Index num_samples,
                               int hold_coefficients) {
  if (X.rows() != num_states || X.cols() < num_samples) {
    X.resize(num_states, num_samples);
    Mu.resize(num_states, num_samples);
  }
  M.resize(num_states, num_states);
  G.resize(num_states, hold_coefficients);
}

namespace {

struct Extremum {
  double value = 0.0;  // y = 0 before the first active sample
  ExtremumLocation at;
};

struct Forward {
  Extremum hi, lo;
  double peak = 0.0, sumsq = 0.0;
  Eigen::Index peak_index = 0;
  bool finite = true;
};

// The jet of o's output on the given side of sample k from the state s (o's rows act on s).
Jet jet_of(const ChannelOutput& o, const double* s, int n, const ChannelInput& in, std::size_t k,
           bool left) {
  double cx = 0.0, cax = 0.0, caax = 0.0;
  for (int j = 0; j < n; ++j) {
    cx += o.c(j) * s[j];
    cax += o.c_a(j) * s[j];
    caax += o.c_aa(j) * s[j];
  }
  const double u = in.u[k];
  const double du = left ? in.du_left[k] : in.du[k];
  const double ddu = left ? in.ddu_left[k] : in.ddu[k];
  const double dddu = left ? in.dddu_left[k] : in.dddu[k];
  return {cx + o.d * u + o.d1 * du, cax + o.c_b * u + o.d * du + o.d1 * ddu,
          caax + o.c_ab * u + o.c_b * du + o.d * ddu + o.d1 * dddu};
}

// The nominal run, storing x_k in column k - first_active of X (the arithmetic, hence the
// values and the chosen candidates, of the forward-sensitivity kernel's nominal part).
template <int N, int P>
Forward forward_pass(int n_runtime, const double* phi, const double* const* gamma,
                     const ChannelOutput& o, const ChannelInput& in, double* X) {
  const int n = N > 0 ? N : n_runtime;
  const double *c = o.c.data(), *c_a = o.c_a.data();
  const Eigen::Index K = in.num_samples, first = in.first_active;
  Forward f;
  auto note = [&](double y, const ExtremumLocation& at, Eigen::Index peak_at) {
    if (y > f.hi.value) f.hi = {y, at};
    if (y < f.lo.value) f.lo = {y, at};
    if (std::abs(y) > f.peak) {
      f.peak = std::abs(y);
      f.peak_index = peak_at;
    }
  };
  double m_prev = 0.0;
  double* x = X;
  for (int i = 0; i < n; ++i) x[i] = 0.0;
  for (Eigen::Index k = first; k < K; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    x = X + static_cast<std::ptrdiff_t>(k - first) * n;
    double cx = 0.0, slope = o.c_b * in.u[kk];
    for (int i = 0; i < n; ++i) {
      cx += c[i] * x[i];
      slope += c_a[i] * x[i];
    }
    const double y = cx + o.d * in.u[kk] + o.d1 * in.du[kk];
    const double y_left = cx + o.d * in.u[kk] + o.d1 * in.du_left[kk];
    const double m = slope + o.d * in.du[kk] + o.d1 * in.ddu[kk];
    const double m_left = slope + o.d * in.du_left[kk] + o.d1 * in.ddu_left[kk];
    f.sumsq += y * y;
    note(y, {ExtremumLocation::kSampleRight, k, 0.0}, k);
    if (y_left != y) note(y_left, {ExtremumLocation::kSampleLeft, k, 0.0}, k);
    if (k > first && has_interior_extremum({0.0, m_prev, 0.0}, {0.0, m_left, 0.0})) {
      const Jet a = jet_of(o, x - n, n, in, kk - 1, false);
      const Jet b = jet_of(o, x, n, in, kk, true);
      const double tau = hermite_stationary_point(a, b, in.step);
      note(hermite_value(a, b, in.step, tau), {ExtremumLocation::kInterSample, k - 1, tau}, k - 1);
    }
    m_prev = m;
    if (k + 1 == K) break;
    double* next = x + n;
    const double* g = in.coeffs.data() + k * P;
    bool input_is_zero = true;
    for (int j = 0; j < P; ++j) input_is_zero = input_is_zero && g[j] == 0.0;
    for (int i = 0; i < n; ++i) {
      double acc = 0.0;
      if (!input_is_zero) {
        for (int j = 0; j < P; ++j) acc += gamma[j][i] * g[j];
      }
      next[i] = acc;
    }
    for (int j = 0; j < n; ++j) {
      const double* col = phi + static_cast<std::ptrdiff_t>(j) * n;
      const double xj = x[j];
      for (int i = 0; i < n; ++i) next[i] += col[i] * xj;
    }
  }
  f.finite = std::isfinite(f.sumsq) && std::isfinite(f.hi.value) && std::isfinite(f.lo.value);
  for (int i = 0; i < n; ++i) f.finite = f.finite && std::isfinite(x[i]);
  return f;
}

// mu_l = Phi^T mu_{l+1} + w_{l+1} from mu_{top-1} = w_top down to mu_first, into Mu's first
// L = top - first columns (w_below is w at top - 1, or null).
template <int N>
void backward_pass(int n_runtime, const double* phi, const double* w_top, const double* w_below,
                   Eigen::Index L, double* Mu) {
  const int n = N > 0 ? N : n_runtime;
  double* mu = Mu + static_cast<std::ptrdiff_t>(L - 1) * n;
  for (int i = 0; i < n; ++i) mu[i] = w_top[i];
  for (Eigen::Index l = L - 2; l >= 0; --l) {
    const double* above = mu;
    mu = Mu + static_cast<std::ptrdiff_t>(l) * n;
    for (int j = 0; j < n; ++j) {
      const double* col = phi + static_cast<std::ptrdiff_t>(j) * n;
      double acc = 0.0;
      for (int i = 0; i < n; ++i) acc += col[i] * above[i];
      mu[j] = acc;
    }
    if (l == L - 2 && w_below != nullptr) {
      for (int i = 0; i < n; ++i) mu[i] += w_below[i];
    }
  }
}

struct Problem {
  const SensitivityDiscretisation* disc;
  Eigen::Index column;
  const SensitivityChannelOutput* out;
  const ChannelInput* in;
  int p;
};

// The gradient of one extremum: its explicit part, then the adjoint sum (docs in the header).
template <int N>
Eigen::VectorXd gradient_of(const Problem& pb, const Extremum& e, AdjointWorkspace& ws) {
  const Discretisation& nom = pb.disc->nominal;
  const int n = static_cast<int>(nom.Phi.rows());
  const auto np = static_cast<std::size_t>(pb.disc->num_parameters());
  const ChannelInput& in = *pb.in;
  const ChannelOutput& o = pb.out->nominal;
  const Eigen::Index first = in.first_active;
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(np));
  if (e.at.kind == ExtremumLocation::kRest) return grad;
  const bool inter = e.at.kind == ExtremumLocation::kInterSample;
  const Eigen::Index top = inter ? e.at.sample + 1 : e.at.sample;
  const auto col = [&](Eigen::Index k) { return ws.X.col(k - first); };
  Eigen::VectorXd w_top, w_below;
  if (!inter) {
    const bool left = e.at.kind == ExtremumLocation::kSampleLeft;
    const auto kk = static_cast<std::size_t>(top);
    for (std::size_t i = 0; i < np; ++i) {
      const ChannelOutput& oi = pb.out->sensitivity[i];
      grad(static_cast<Eigen::Index>(i)) =
          oi.c.dot(col(top)) + oi.d * in.u[kk] + oi.d1 * (left ? in.du_left[kk] : in.du[kk]);
    }
    w_top = o.c.transpose();
  } else {
    const auto ka = static_cast<std::size_t>(top - 1), kb = static_cast<std::size_t>(top);
    const double h = in.step, tau = e.at.tau;
    for (std::size_t i = 0; i < np; ++i) {
      const ChannelOutput& oi = pb.out->sensitivity[i];
      grad(static_cast<Eigen::Index>(i)) =
          hermite_value(jet_of(oi, col(top - 1).data(), n, in, ka, false),
                        jet_of(oi, col(top).data(), n, in, kb, true), h, tau);
    }
    // The interpolant is linear in the jets: its weights on (y, y', y'') at both ends.
    const Jet zero{}, e0{1.0, 0.0, 0.0}, e1{0.0, 1.0, 0.0}, e2{0.0, 0.0, 1.0};
    const auto row = [&](double w0, double w1, double w2) {
      return Eigen::VectorXd((w0 * o.c + w1 * o.c_a + w2 * o.c_aa).transpose());
    };
    w_below = row(hermite_value(e0, zero, h, tau), hermite_value(e1, zero, h, tau),
                  hermite_value(e2, zero, h, tau));
    w_top = row(hermite_value(zero, e0, h, tau), hermite_value(zero, e1, h, tau),
                hermite_value(zero, e2, h, tau));
  }
  const Eigen::Index L = top - first;  // steps first .. top - 1 move x_i,top
  if (L <= 0) return grad;
  backward_pass<N>(n, nom.Phi.data(), w_top.data(), inter ? w_below.data() : nullptr, L,
                   ws.Mu.data());
  const auto Mu = ws.Mu.leftCols(L);
  ws.M.noalias() = Mu * ws.X.leftCols(L).transpose();
  const Eigen::Map<const Eigen::MatrixXd> coeffs(in.coeffs.data() + first * pb.p, pb.p, L);
  ws.G.noalias() = Mu * coeffs.transpose();
  for (std::size_t i = 0; i < np; ++i) {
    double acc = pb.disc->dPhi[i].cwiseProduct(ws.M).sum();
    for (int j = 0; j < pb.p; ++j) {
      acc += pb.disc->dGamma[i][static_cast<std::size_t>(j)].col(pb.column).dot(ws.G.col(j));
    }
    grad(static_cast<Eigen::Index>(i)) += acc;
  }
  return grad;
}

template <int N, int P>
SensitivityChannelResult run(const Problem& pb, AdjointWorkspace& ws) {
  const Discretisation& nom = pb.disc->nominal;
  const int n = static_cast<int>(nom.Phi.rows());
  const double* gamma[P];
  for (int j = 0; j < P; ++j)
    gamma[j] = nom.Gamma[static_cast<std::size_t>(j)].col(pb.column).data();
  const Forward f =
      forward_pass<N, P>(n, nom.Phi.data(), gamma, pb.out->nominal, *pb.in, ws.X.data());
  SensitivityChannelResult r;
  r.value.max = f.hi.value;
  r.value.min = f.lo.value;
  r.value.peak_abs = f.peak;
  const Eigen::Index K = pb.in->num_samples;
  r.value.rms = K > 0 ? std::sqrt(f.sumsq / static_cast<double>(K)) : 0.0;
  r.value.peak_index = f.peak_index;
  r.at_max = f.hi.at;
  r.at_min = f.lo.at;
  if (!f.finite) {
    r.value.finite = false;
    return r;
  }
  r.d_max = gradient_of<N>(pb, f.hi, ws);
  r.d_min = gradient_of<N>(pb, f.lo, ws);
  r.value.finite = r.d_max.allFinite() && r.d_min.allFinite();
  return r;
}

template <int P>
SensitivityChannelResult dispatch(int n, const Problem& pb, AdjointWorkspace& ws) {
  switch (n) {
#define HISNET_ADJOINT_CASE(NN) \
  case NN:                      \
    return run<NN, P>(pb, ws);
    HISNET_ADJOINT_CASE(8)
    HISNET_ADJOINT_CASE(9)
    HISNET_ADJOINT_CASE(10)
    HISNET_ADJOINT_CASE(11)
    HISNET_ADJOINT_CASE(12)
#undef HISNET_ADJOINT_CASE
    default:
      return run<0, P>(pb, ws);
  }
}

}  // namespace

SensitivityChannelResult run_channel_with_adjoint(const SensitivityDiscretisation& disc,
                                                  Eigen::Index column,
                                                  const SensitivityChannelOutput& output,
                                                  const ChannelInput& input,
                                                  AdjointWorkspace& workspace) {
  const Discretisation& nom = disc.nominal;
  const Eigen::Index n = nom.Phi.rows();
  const int p = hold_coefficient_count(nom.hold);
  check_sensitivity_channel_arguments(disc, column, output, input, "run_channel_with_adjoint");
  const Eigen::Index K = input.num_samples;
  workspace.reserve(n, K > input.first_active ? K - input.first_active : 1, p);
  const Problem pb{&disc, column, &output, &input, p};
  const int ni = static_cast<int>(n);
  return p == 2 ? dispatch<2>(ni, pb, workspace) : dispatch<4>(ni, pb, workspace);
}

}  // namespace hisnet::runtime
