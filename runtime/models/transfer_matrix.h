#pragma once
/// \file
/// The half-car transfer-function matrix H(s) (9 outputs × 3 inputs, docs/MODEL.md §2) as
/// polynomial coefficients from a generated host evaluator: one shared denominator and a
/// numerator per entry, ascending powers of s. High-order coefficients are ill-conditioned
/// (docs/PEER_LESSONS.md lesson 3): use them for closed-form analysis and frequency responses,
/// and the state space for time simulation.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string_view>
#include <vector>

#include "runtime/numerics/polynomial.h"

namespace hisnet::runtime {

struct TransferMatrix {
  Polynomial den;
  std::array<std::array<Polynomial, 3>, 9> num;  ///< [output][input]

  /// One entry at complex s. For |s| > 1 the polynomials are evaluated reversed in 1/s, which
  /// keeps the high powers from overflowing the sum.
  std::complex<double> evaluate(int output, int input, std::complex<double> s) const;
  /// All 27 entries.
  Eigen::MatrixXcd evaluate(std::complex<double> s) const;
  /// One entry's frequency response: evaluate(output, input, s) at s = j 2π f for each f (Hz)
  /// of `frequencies_hz`, in order.
  std::vector<std::complex<double>> frequency_response(
      int output, int input, const std::vector<double>& frequencies_hz) const;
};

/// n log-spaced frequencies (Hz) from fmin_hz to fmax_hz: f_k = fmin (fmax/fmin)^(k/(n-1)),
/// k = 0..n-1. The first is fmin exactly, the last fmax to rounding (about one ulp). Throws
/// OptionError naming the parameter, its value and the allowed range unless 0 < fmin < fmax,
/// both finite, and n >= 2.
std::vector<double> log_frequency_grid(double fmin_hz, double fmax_hz, int n);

/// Index of an input (z_rL, z_rR, M_x) or output name (z_s theta zdd_s Delta_L Delta_R F_L F_R
/// F_tL F_tR); throws OptionError listing the names.
int transfer_input_index(std::string_view name);
int transfer_output_index(std::string_view name);

/// p(s)/q(s) evaluated stably (reversed in 1/s when |s| > 1).
std::complex<double> evaluate_ratio(const Polynomial& p, const Polynomial& q,
                                    std::complex<double> s);

}  // namespace hisnet::runtime
