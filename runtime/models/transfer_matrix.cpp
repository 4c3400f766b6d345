#include "runtime/models/transfer_matrix.h"

#include <cmath>
#include <limits>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/numerics/validation.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {

std::complex<double> evaluate_ratio(const Polynomial& p, const Polynomial& q,
                                    std::complex<double> s) {
  const int dp = degree(p), dq = degree(q);
  if (dp < 0) return 0.0;
  if (std::abs(s) <= 1.0) return evaluate(p, s) / evaluate(q, s);
  // p(s)/q(s) = s^(dp-dq) · p̃(1/s)/q̃(1/s), p̃ the reversed coefficients.
  const std::complex<double> z = 1.0 / s;
  std::complex<double> a = 0.0, b = 0.0;
  for (int k = 0; k <= dp; ++k) a = a * z + p[static_cast<size_t>(k)];
  for (int k = 0; k <= dq; ++k) b = b * z + q[static_cast<size_t>(k)];
  return std::pow(s, dp - dq) * (a / b);
}

std::complex<double> TransferMatrix::evaluate(int output, int input, std::complex<double> s) const {
  return evaluate_ratio(num.at(static_cast<size_t>(output)).at(static_cast<size_t>(input)), den, s);
}

Eigen::MatrixXcd TransferMatrix::evaluate(std::complex<double> s) const {
  Eigen::MatrixXcd h(9, 3);
  for (int o = 0; o < 9; ++o) {
    for (int u = 0; u < 3; ++u) h(o, u) = evaluate(o, u, s);
  }
  return h;
}

std::vector<std::complex<double>> TransferMatrix::frequency_response(
    int output, int input, const std::vector<double>& frequencies_hz) const {
  std::vector<std::complex<double>> values;
  values.reserve(frequencies_hz.size());
  for (const double f : frequencies_hz) {
    values.push_back(evaluate(output, input, {0.0, 2 * M_PI * f}));  // s = j 2π f
  }
  return values;
}

std::vector<double> log_frequency_grid(double fmin_hz, double fmax_hz, int n) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  require_in_interval<OptionError>("log_frequency_grid: fmin_hz", fmin_hz, {0.0, kInf, true, true},
                                   "Hz");
  require_in_interval<OptionError>("log_frequency_grid: fmax_hz", fmax_hz,
                                   {fmin_hz, kInf, true, true}, "Hz");
  require_in_interval<OptionError>("log_frequency_grid: n", n, {2.0, kInf, false, true}, "points");
  const double ratio = fmax_hz / fmin_hz;
  if (!std::isfinite(ratio)) {
    throw OptionError("log_frequency_grid: fmax_hz / fmin_hz = " + format_number(fmax_hz) + " / " +
                      format_number(fmin_hz) + " overflows; allowed: a finite ratio");
  }
  std::vector<double> f(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    f[static_cast<size_t>(k)] = fmin_hz * std::pow(ratio, k / double(n - 1));
  }
  return f;
}

namespace {
template <size_t N>
int index_in(const std::array<std::string_view, N>& names, std::string_view name,
             const char* what) {
  for (size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  std::string list;
  for (auto n : names) list += (list.empty() ? "" : " ") + std::string(n);
  throw OptionError("unknown " + std::string(what) + " '" + std::string(name) +
                    "'; expected one of: " + list);
}
}  // namespace

int transfer_input_index(std::string_view name) {
  return index_in(half_car::kInputNames, name, "input");
}
int transfer_output_index(std::string_view name) {
  return index_in(half_car::kOutputNames, name, "output");
}

}  // namespace hisnet::runtime
