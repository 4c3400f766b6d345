// A network's passive realisation with the identity storage (network_storage_form.h).
#include "study/network_storage_form.h"

#include <cmath>

#include "network/element.h"
#include "runtime/errors.h"

namespace hisnet::study {

using runtime::PassiveRealisation;

namespace {

PassiveRealisation constant(double d, double l) {
  PassiveRealisation r;
  r.A.resize(0, 0);
  r.b.resize(0);
  r.c.resize(0);
  r.d = d;
  r.l = l;
  return r;
}

PassiveRealisation one_state(double gain) {  // gain / s: A = 0, b = c = sqrt(gain)
  PassiveRealisation r;
  r.A = Eigen::MatrixXd::Zero(1, 1);
  r.b = Eigen::VectorXd::Constant(1, std::sqrt(gain));
  r.c = r.b;
  return r;
}

// The port relation summed (series impedances, parallel admittances): block-diagonal states.
PassiveRealisation sum(const PassiveRealisation& a, const PassiveRealisation& b) {
  const int n = a.states(), m = b.states();
  PassiveRealisation r;
  r.A = Eigen::MatrixXd::Zero(n + m, n + m);
  r.A.topLeftCorner(n, n) = a.A;
  r.A.bottomRightCorner(m, m) = b.A;
  r.b.resize(n + m);
  r.b << a.b, b.b;
  r.c.resize(n + m);
  r.c << a.c, b.c;
  r.d = a.d + b.d;
  r.l = a.l + b.l;
  return r;
}

// The inverse port relation (impedance <-> admittance) with the same storage.
PassiveRealisation inverse(const PassiveRealisation& z) {
  const int n = z.states();
  PassiveRealisation y;
  if (z.l > 0) {
    // p = l q' + c^T x + d q, x' = A x + b q. New state x_L = sqrt(l) q first:
    // x_L' = (p - c^T x - d q) / sqrt(l), q = x_L / sqrt(l).
    const double s = std::sqrt(z.l);
    y.A = Eigen::MatrixXd::Zero(n + 1, n + 1);
    y.A(0, 0) = -z.d / z.l;
    y.A.block(0, 1, 1, n) = -z.c.transpose() / s;
    y.A.block(1, 0, n, 1) = z.b / s;
    y.A.bottomRightCorner(n, n) = z.A;
    y.b = Eigen::VectorXd::Zero(n + 1);
    y.b(0) = 1.0 / s;
    y.c = y.b;
    return y;
  }
  // A feedthrough that is rounding noise next to the dynamic part (|c| |b| / |A| at s ~ |A|)
  // counts as none: inverting it would give entries near 1/d.
  const double dynamic = n > 0 && z.A.norm() > 0 ? z.b.norm() * z.c.norm() / z.A.norm() : 0.0;
  if (z.d > 1e-12 * dynamic) {  // q = (p - c^T x) / d
    y.A = z.A - z.b * z.c.transpose() / z.d;
    y.b = z.b / z.d;
    y.c = -z.c / z.d;
    y.d = 1.0 / z.d;
    return y;
  }
  // Strictly proper: passivity with the identity storage forces b = c, and beta = b^T b > 0.
  // q = (p' - b^T A x) / beta; xi = x - b p / beta lies in b's orthogonal complement V, and
  // |x|^2 = |xi|^2 + p^2 / beta: the storage |eta|^2 / 2 + l' p^2 / 2 with l' = 1 / beta.
  const double beta = z.b.squaredNorm();
  if (!(beta > 0) || (z.b - z.c).norm() > 1e-12 * std::sqrt(beta)) {
    throw runtime::ModelError(
        "a network with no impedance: its port relation is identically zero (an open or "
        "short circuit), so it cannot be inverted");
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(z.b);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd V = Q.rightCols(n - 1);
  y.A = V.transpose() * z.A * V;
  y.b = V.transpose() * z.A * z.b / beta;
  y.c = -V.transpose() * z.A.transpose() * z.b / beta;
  y.d = -z.b.dot(z.A * z.b) / (beta * beta);
  // A skew A gives d = 0 up to rounding: keep it exactly 0 then (the scale is |A| / beta).
  if (std::abs(y.d) <= 1e-12 * z.A.norm() / beta) y.d = 0.0;
  y.l = 1.0 / beta;
  return y;
}

struct Forms {
  PassiveRealisation Z, Y;
};

Forms forms(const SpNetwork& net, const std::map<std::string, double>& values) {
  if (net.type() == SpNetwork::Type::Element) {
    const auto it = values.find(net.name());
    if (it == values.end() || !(std::isfinite(it->second) && it->second > 0)) {
      throw runtime::OptionError(net.name(), it == values.end()
                                                 ? "has no value"
                                                 : "must be finite and > 0 for a realisation");
    }
    const double v = it->second;
    switch (net.kind()) {
      case ElementKind::Resistance:
        return {constant(v, 0), constant(1 / v, 0)};
      case ElementKind::Inertance:
        return {constant(0, v), one_state(1 / v)};
      case ElementKind::Compliance:
        return {one_state(1 / v), constant(0, v)};
    }
  }
  const bool series = net.type() == SpNetwork::Type::Series;
  PassiveRealisation total;
  bool first = true;
  for (const SpNetwork& part : net.parts()) {
    const Forms f = forms(part, values);
    const PassiveRealisation& r = series ? f.Z : f.Y;
    total = first ? r : sum(total, r);
    first = false;
  }
  const PassiveRealisation other = inverse(total);
  return series ? Forms{total, other} : Forms{other, total};
}

}  // namespace

PassiveRealisation storage_form(const SpNetwork& network,
                                const std::map<std::string, double>& values) {
  return forms(network, values).Z;
}

PassiveRealisation padded(const PassiveRealisation& r, int extra) {
  PassiveRealisation pad;
  pad.A = Eigen::MatrixXd::Zero(extra, extra);
  pad.b = Eigen::VectorXd::Zero(extra);
  pad.c = pad.b;
  return sum(r, pad);
}

}  // namespace hisnet::study
