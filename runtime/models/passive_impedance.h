#pragma once
/// \file
/// Every passive (positive-real) branch impedance of a given McMillan degree, by a
/// parametrisation that is passive for every parameter value (docs/MODEL.md §7.4): the
/// port-Hamiltonian form with the storage H = |x|^2 / 2 + L q^2 / 2,
///
///   x' = (J - R) x + (G - P) q,   p = (G + P)^T x + S q + L q',
///   J = -J^T,   W = [[R, P], [P^T, S]] = M M^T >= 0,   L >= 0,
///
/// so that dH/dt - p q = -[x; q]^T W [x; q] <= 0: Z(s) = p/q is positive real (Re Z(jw) >= 0)
/// whatever J, M, G and L are. Every positive-real Z with a minimal realisation
/// has such a form (the positive-real lemma gives a storage X > 0; x -> X^(1/2) x makes it the
/// identity), so n states with L = 0 and n - 1 states with L > 0 (a pole at infinity) cover every
/// passive Z of degree <= n. The parameters are in normalised units (s = w0 sigma, Z = Z0 z) and
/// each is an entry e = E sinh(a u) / sinh(a) of u in [-1, 1], which spans decades near both
/// signs.

#include <complex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/polynomial.h"

namespace hisnet::runtime {

/// Z(s) = l s + c^T (s I - A)^-1 b + d (SI units, or normalised ones).
struct PassiveRealisation {
  Eigen::MatrixXd A;
  Eigen::VectorXd b, c;
  double d = 0.0;
  double l = 0.0;

  int states() const { return static_cast<int>(A.rows()); }
};

/// Z(s) evaluated directly (a linear solve).
std::complex<double> impedance(const PassiveRealisation& r, std::complex<double> s);

/// Z = num/den, den monic of degree states() (Faddeev-LeVerrier), ascending powers.
struct ImpedancePolynomials {
  Polynomial num, den;
};
ImpedancePolynomials impedance_polynomials(const PassiveRealisation& r);

/// The positive-real lemma with the storage X = I: the largest eigenvalue of the symmetric
/// [[A + A^T, b - c], [(b - c)^T, -2 d]] together with -l. <= 0 (to rounding) iff
/// d/dt |x|^2/2 <= p q for every q, i.e. the realisation is passive with that storage.
double storage_violation(const PassiveRealisation& r);

/// min over w in a log grid [w_lo, w_hi] of Re Z(jw) / |Z(jw)| computed from num/den (an
/// independent check of passivity; 0 where Z(jw) = 0). `points` >= 2.
double min_real_part_ratio(const ImpedancePolynomials& z, double w_lo, double w_hi, int points);

/// The family of degree-n impedances: `states` states, and a series L s term when `improper`.
class PassiveImpedanceFamily {
 public:
  /// Z0 (Pa s/m^3) and w0 (rad/s) > 0 set the normalised units; states in [0, 6]; improper or
  /// states > 0. Throws OptionError otherwise.
  PassiveImpedanceFamily(int states, bool improper, double Z0, double w0);

  int states() const { return n_; }
  bool improper() const { return improper_; }
  /// McMillan degree of a generic member: states + (improper ? 1 : 0).
  int degree() const { return n_ + (improper_ ? 1 : 0); }
  /// n(n-1)/2 (J) + (n+1)(n+2)/2 (M) + n (G) + (improper ? 1 : 0).
  int parameter_count() const;
  /// Names of the parameters: J01.., M00.., G0.., L.
  std::vector<std::string> parameter_names() const;

  /// The realisation (SI units) of u in [-1, 1]^parameter_count(). Throws OptionError for a
  /// wrong size.
  PassiveRealisation realise(std::span<const double> u) const;
  /// The parameters of a realisation (SI units) that is passive with storage X = I
  /// (storage_violation <= tolerance), or nothing when it is not, has another number of states,
  /// an L term the family lacks, or an entry beyond the range.
  std::optional<std::vector<double>> parameters_of(const PassiveRealisation& r) const;

  /// The largest normalised entry |e| (u = +-1).
  static constexpr double kEntryRange = 1e3;
  /// a of e = E sinh(a u) / sinh(a).
  static constexpr double kEntryShape = 10.0;

 private:
  int n_;
  bool improper_;
  double Z0_, w0_;
};

}  // namespace hisnet::runtime
