// The passive impedances of one degree (passive_impedance.h; docs/MODEL.md §7.4).
#include "runtime/models/passive_impedance.h"

#include <cmath>
#include <string>

#include "runtime/errors.h"

namespace hisnet::runtime {

namespace {

double entry_of(double u) {
  constexpr double a = PassiveImpedanceFamily::kEntryShape;
  return PassiveImpedanceFamily::kEntryRange * std::sinh(a * u) / std::sinh(a);
}

std::optional<double> unit_of(double e) {
  constexpr double a = PassiveImpedanceFamily::kEntryShape;
  const double u = std::asinh(e * std::sinh(a) / PassiveImpedanceFamily::kEntryRange) / a;
  if (!(std::abs(u) <= 1.0)) return std::nullopt;
  return u;
}

}  // namespace

std::complex<double> impedance(const PassiveRealisation& r, std::complex<double> s) {
  std::complex<double> z = r.l * s + r.d;
  if (r.states() == 0) return z;
  const Eigen::MatrixXcd M =
      s * Eigen::MatrixXcd::Identity(r.states(), r.states()) - r.A.cast<std::complex<double>>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(r.b.cast<std::complex<double>>());
  return z + r.c.cast<std::complex<double>>().dot(x);  // dot conjugates its first argument
}

ImpedancePolynomials impedance_polynomials(const PassiveRealisation& r) {
  const int n = r.states();
  // Faddeev-LeVerrier: det(sI - A) = sum_k a_k s^k (a_n = 1), adj(sI - A) = sum_k N_k s^(n-1-k).
  Polynomial den(static_cast<std::size_t>(n) + 1, 0.0);
  den[static_cast<std::size_t>(n)] = 1.0;
  Polynomial strictly(static_cast<std::size_t>(std::max(n, 1)), 0.0);  // c^T adj b
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
  for (int k = 1; k <= n; ++k) {
    strictly[static_cast<std::size_t>(n - k)] = r.c.dot(N * r.b);
    const Eigen::MatrixXd AN = r.A * N;
    const double a = -AN.trace() / k;
    den[static_cast<std::size_t>(n - k)] = a;
    N = AN + a * Eigen::MatrixXd::Identity(n, n);
  }
  // num = (l s + d) den + c^T adj b.
  Polynomial num = add(multiply({r.d, r.l}, den), n > 0 ? strictly : Polynomial{});
  return {num, den};
}

double storage_violation(const PassiveRealisation& r) {
  const int n = r.states();
  Eigen::MatrixXd K(n + 1, n + 1);
  K.topLeftCorner(n, n) = r.A + r.A.transpose();
  K.topRightCorner(n, 1) = r.b - r.c;
  K.bottomLeftCorner(1, n) = (r.b - r.c).transpose();
  K(n, n) = -2.0 * r.d;
  const double top = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues().maxCoeff();
  return std::max(top, -r.l);
}

double min_real_part_ratio(const ImpedancePolynomials& z, double w_lo, double w_hi, int points) {
  double worst = 1.0;
  for (int k = 0; k < points; ++k) {
    const double w = w_lo * std::pow(w_hi / w_lo, static_cast<double>(k) / (points - 1));
    const std::complex<double> s(0.0, w);
    const std::complex<double> Z = evaluate(z.num, s) / evaluate(z.den, s);
    if (std::abs(Z) == 0.0) continue;
    worst = std::min(worst, Z.real() / std::abs(Z));
  }
  return worst;
}

PassiveImpedanceFamily::PassiveImpedanceFamily(int states, bool improper, double Z0, double w0)
    : n_(states), improper_(improper), Z0_(Z0), w0_(w0) {
  if (states < 0 || states > 6) {
    throw OptionError("states", std::to_string(states) + " is out of range [0, 6]");
  }
  if (states == 0 && !improper) {
    throw OptionError("states", "0 states without an L term is a constant: not a family");
  }
  if (!(Z0 > 0 && std::isfinite(Z0)) || !(w0 > 0 && std::isfinite(w0))) {
    throw OptionError("Z0, w0", "the normalising impedance and frequency must be finite and > 0");
  }
}

int PassiveImpedanceFamily::parameter_count() const {
  return n_ * (n_ - 1) / 2 + (n_ + 1) * (n_ + 2) / 2 + n_ + (improper_ ? 1 : 0);
}

std::vector<std::string> PassiveImpedanceFamily::parameter_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_; ++j) out.push_back("J" + std::to_string(i) + std::to_string(j));
  }
  for (int i = 0; i <= n_; ++i) {
    for (int j = 0; j <= i; ++j) out.push_back("M" + std::to_string(i) + std::to_string(j));
  }
  for (int i = 0; i < n_; ++i) out.push_back("G" + std::to_string(i));
  if (improper_) out.push_back("L");
  return out;
}

PassiveRealisation PassiveImpedanceFamily::realise(std::span<const double> u) const {
  if (static_cast<int>(u.size()) != parameter_count()) {
    throw OptionError("passive impedance", std::to_string(u.size()) +
                                               " parameters for a family of " +
                                               std::to_string(parameter_count()));
  }
  std::size_t k = 0;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_; ++j) {
      J(i, j) = entry_of(u[k++]);
      J(j, i) = -J(i, j);
    }
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n_ + 1, n_ + 1);
  for (int i = 0; i <= n_; ++i) {
    for (int j = 0; j <= i; ++j) M(i, j) = entry_of(u[k++]);
  }
  Eigen::VectorXd G(n_);
  for (int i = 0; i < n_; ++i) G(i) = entry_of(u[k++]);
  const double e_l = improper_ ? entry_of(u[k++]) : 0.0;
  const Eigen::MatrixXd W = M * M.transpose();
  const Eigen::MatrixXd R = W.topLeftCorner(n_, n_);
  const Eigen::VectorXd P = W.topRightCorner(n_, 1);
  // Normalised: z(sigma) = l sigma + c^T (sigma I - A)^-1 b + d. In SI units, s = w0 sigma and
  // Z = Z0 z: A -> w0 A, b and c -> sqrt(Z0 w0) b and c (the storage stays |x|^2 / 2),
  // d -> Z0 d, l -> Z0 l / w0.
  const double bc = std::sqrt(Z0_ * w0_);
  PassiveRealisation r;
  r.A = w0_ * (J - R);
  r.b = bc * (G - P);
  r.c = bc * (G + P);
  r.d = Z0_ * W(n_, n_);
  r.l = Z0_ * e_l * e_l / w0_;
  return r;
}

std::optional<std::vector<double>> PassiveImpedanceFamily::parameters_of(
    const PassiveRealisation& r) const {
  if (r.states() != n_ || (r.l > 0 && !improper_) || r.l < 0) return std::nullopt;
  // Back to normalised units, then J, W and G from A, b, c, d (the inverse of realise()).
  const double bc = std::sqrt(Z0_ * w0_);
  const Eigen::MatrixXd A = r.A / w0_;
  const Eigen::VectorXd b = r.b / bc, c = r.c / bc;
  Eigen::MatrixXd W(n_ + 1, n_ + 1);
  W.topLeftCorner(n_, n_) = -(A + A.transpose()) / 2.0;
  W.topRightCorner(n_, 1) = (c - b) / 2.0;
  W.bottomLeftCorner(1, n_) = ((c - b) / 2.0).transpose();
  W(n_, n_) = r.d / Z0_;
  const Eigen::MatrixXd J = (A - A.transpose()) / 2.0;
  const Eigen::VectorXd G = (b + c) / 2.0;
  // W = V diag(lambda) V^T >= 0; B = V diag(sqrt lambda) has B B^T = W, and B^T = Q T (QR)
  // gives the lower-triangular M = T^T with M M^T = W.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(W);
  const double scale = std::max(1.0, eig.eigenvalues().cwiseAbs().maxCoeff());
  if (eig.eigenvalues().minCoeff() < -1e-10 * scale) return std::nullopt;  // not X = I passive
  const Eigen::MatrixXd B =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(B.transpose());
  Eigen::MatrixXd M = qr.matrixQR().triangularView<Eigen::Upper>().toDenseMatrix().transpose();
  std::vector<double> u;
  const auto push = [&](double e) {
    const std::optional<double> x = unit_of(e);
    if (x) u.push_back(*x);
    return x.has_value();
  };
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_; ++j) {
      if (!push(J(i, j))) return std::nullopt;
    }
  }
  for (int i = 0; i <= n_; ++i) {
    for (int j = 0; j <= i; ++j) {
      if (!push(M(i, j))) return std::nullopt;
    }
  }
  for (int i = 0; i < n_; ++i) {
    if (!push(G(i))) return std::nullopt;
  }
  if (improper_ && !push(std::sqrt(r.l * w0_ / Z0_))) return std::nullopt;
  return u;
}

}  // namespace hisnet::runtime
