#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/vehicle/port_split.h"

namespace hisnet::runtime {
namespace {

// Degree ignoring trailing exact zeros; -1 for the zero polynomial (allocation-free).
int effective_degree(const std::vector<double>& c) {
  for (std::size_t k = c.size(); k > 0; --k) {
    if (c[k - 1] != 0.0) return static_cast<int>(k) - 1;
  }
  return -1;
}

std::string entry_name(std::string_view label, int i, int j) {
  return std::string(label) + ": H[" + std::to_string(i) + "][" + std::to_string(j) + "]";
}

double coefficient(const std::vector<double>& c, int m) {
  return m < static_cast<int>(c.size()) ? c[static_cast<std::size_t>(m)] : 0.0;
}

void check_finite(const std::vector<double>& c, const std::string& what) {
  for (std::size_t m = 0; m < c.size(); ++m) {
    if (!std::isfinite(c[m])) {
      throw ModelError(what + " has a coefficient that is not finite (s^" + std::to_string(m) +
                       ": " + format_number(c[m]) + ")");
    }
  }
}

void check_shape(const PortMatrixView& h, std::string_view label) {
  const int k = h.ports;
  if (k < 1 || k > kMaxPorts) {
    throw ModelError(std::string(label) + ": " + std::to_string(k) +
                     " ports (a pipeline has 1 to " + std::to_string(kMaxPorts) + ")");
  }
  if (h.num.size() != static_cast<std::size_t>(k * k)) {
    throw ModelError(std::string(label) + ": " + std::to_string(h.num.size()) + " numerators for " +
                     std::to_string(k) + " ports (need " + std::to_string(k * k) + ", row-major)");
  }
}

void check_distinct_chambers(const PortOperator& h, std::string_view label) {
  const int k = h.ports();
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < i; ++j) {
      if (h.chambers[static_cast<std::size_t>(i)] == h.chambers[static_cast<std::size_t>(j)]) {
        throw ModelError(std::string(label) + ": chamber " +
                         std::string(chamber_name(h.chambers[static_cast<std::size_t>(i)])) +
                         " is ports " + std::to_string(j) + " and " + std::to_string(i));
      }
    }
  }
}

void check_symmetric(const PortMatrixView& h, std::string_view label) {
  const int k = h.ports;
  std::size_t longest = 0;
  for (const auto& c : h.num) longest = std::max(longest, c.size());
  for (int m = 0; m < static_cast<int>(longest); ++m) {
    double scale = 0.0;
    for (const auto& c : h.num) scale = std::max(scale, std::abs(coefficient(c, m)));
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        const double a = coefficient(h.num[static_cast<std::size_t>(i * k + j)], m);
        const double b = coefficient(h.num[static_cast<std::size_t>(j * k + i)], m);
        if (std::abs(a - b) > 1e-10 * std::max(std::abs(a), std::abs(b)) + 1e-13 * scale) {
          throw ModelError(entry_name(label, i, j) + " and H[" + std::to_string(j) + "][" +
                           std::to_string(i) + "] differ at s^" + std::to_string(m) + " (" +
                           format_number(a) + " vs " + format_number(b) +
                           "): a reciprocal network has a symmetric port impedance");
        }
      }
    }
  }
}

}  // namespace

std::string_view chamber_name(Chamber c) {
  switch (c) {
    case Chamber::LeftUpper:
      return "LeftUpper";
    case Chamber::LeftLower:
      return "LeftLower";
    case Chamber::RightUpper:
      return "RightUpper";
    case Chamber::RightLower:
      return "RightLower";
  }
  return "unknown chamber";
}

void validate_port_operator(const PortOperator& h, std::string_view label) {
  check_shape(view_of(h), label);  // the port count first, as before the shared checks
  check_distinct_chambers(h, label);
  validate_port_matrix(view_of(h), label);
}

void validate_port_matrix(const PortMatrixView& h, std::string_view label) {
  check_shape(h, label);
  const int k = h.ports;
  check_finite(h.den, std::string(label) + ": den");
  const int n = effective_degree(h.den);
  if (n < 0) throw ModelError(std::string(label) + ": den is the zero polynomial");
  if (n > kMaxPortOrder) {
    throw ModelError(std::string(label) + ": deg den = " + std::to_string(n) +
                     " exceeds the largest pipeline order the state space realises (" +
                     std::to_string(kMaxPortOrder) + ")");
  }
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      const auto& c = h.num[static_cast<std::size_t>(i * k + j)];
      check_finite(c, entry_name(label, i, j));
      const int d = effective_degree(c);
      if (d > n + 2) {
        throw ModelError(entry_name(label, i, j) + " has deg num = " + std::to_string(d) +
                         " > deg den + 2 = " + std::to_string(n + 2) +
                         " (an excess above 2 would differentiate acceleration)");
      }
    }
  }
  check_symmetric(h, label);
}

Eigen::MatrixXcd evaluate_port_operator(const PortOperator& h, std::complex<double> s) {
  return evaluate_port_matrix(view_of(h), s);
}

Eigen::MatrixXcd evaluate_port_matrix(const PortMatrixView& h, std::complex<double> s) {
  const int k = h.ports;
  auto horner = [s](const std::vector<double>& c) {
    std::complex<double> v = 0.0;
    for (std::size_t m = c.size(); m > 0; --m) v = v * s + c[m - 1];
    return v;
  };
  const std::complex<double> d = horner(h.den);
  Eigen::MatrixXcd H(k, k);
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) H(i, j) = horner(h.num[static_cast<std::size_t>(i * k + j)]) / d;
  }
  return H;
}

void split_port_operator(const PortOperator& h, std::string_view label, PortSplit& out) {
  check_shape(view_of(h), label);  // the port count first, as before the shared checks
  check_distinct_chambers(h, label);
  split_port_matrix(view_of(h), label, out);
}

void split_port_matrix(const PortMatrixView& h, std::string_view label, PortSplit& out) {
  validate_port_matrix(h, label);
  const int k = h.ports;
  const int n = effective_degree(h.den);
  out.M2.setZero(k, k);
  out.M1.setZero(k, k);
  out.M0.setZero(k, k);
  out.remainder.setZero(k, k * n);
  out.denominator.resize(n + 1);
  for (int m = 0; m <= n; ++m) out.denominator(m) = h.den[static_cast<std::size_t>(m)];
  const double lead = out.denominator(n);
  double work[kMaxPortOrder + 3];
  for (int i = 0; i < k; ++i) {
    for (int j = i; j < k; ++j) {
      // Long division of the symmetrised entry: work = quotient * den + remainder.
      const auto& a = h.num[static_cast<std::size_t>(i * k + j)];
      const auto& b = h.num[static_cast<std::size_t>(j * k + i)];
      const int dn = std::max(effective_degree(a), effective_degree(b));
      for (int m = 0; m < n + 3; ++m) work[m] = 0.0;
      for (int m = 0; m <= dn; ++m) work[m] = 0.5 * (coefficient(a, m) + coefficient(b, m));
      double quotient[3] = {0.0, 0.0, 0.0};
      for (int q = dn - n; q >= 0; --q) {
        const double c = work[q + n] / lead;
        quotient[q] = c;
        for (int m = 0; m <= n; ++m) work[q + m] -= c * out.denominator(m);
        work[q + n] = 0.0;  // exact by construction
      }
      out.M0(i, j) = out.M0(j, i) = quotient[0];
      out.M1(i, j) = out.M1(j, i) = quotient[1];
      out.M2(i, j) = out.M2(j, i) = quotient[2];
      for (int m = 0; m < n; ++m) {
        out.remainder(i, m * k + j) = work[m];
        out.remainder(j, m * k + i) = work[m];
      }
    }
  }
}

PortSplit split_port_operator(const PortOperator& h, std::string_view label) {
  PortSplit out;
  split_port_operator(h, label, out);
  return out;
}

Eigen::MatrixXcd evaluate_port_remainder(const PortSplit& split, std::complex<double> s) {
  const int k = split.ports(), n = split.order();
  Eigen::MatrixXcd N = Eigen::MatrixXcd::Zero(k, k);
  for (int m = n - 1; m >= 0; --m) {
    N = N * s + split.remainder.middleCols(m * k, k).cast<std::complex<double>>();
  }
  std::complex<double> d = 0.0;
  for (int m = n; m >= 0; --m) d = d * s + split.denominator(m);
  return N / d;
}

PortOperator port_operator_from_branch(const VehicleParameters& p, const BranchOperator& G,
                                       char pipeline) {
  if (pipeline != 'A' && pipeline != 'B') {
    throw std::invalid_argument(std::string("port_operator_from_branch: pipeline '") + pipeline +
                                "' (not 'A' or 'B')");
  }
  validate_branch(G, std::string("branch ") + pipeline);
  PortOperator h;
  h.chambers = pipeline == 'A' ? std::vector<Chamber>{Chamber::LeftUpper, Chamber::RightLower}
                               : std::vector<Chamber>{Chamber::LeftLower, Chamber::RightUpper};
  const double valve[2] = {pipeline == 'A' ? p.R_u : p.R_l, pipeline == 'A' ? p.R_l : p.R_u};
  h.den = G.Q;
  h.num.assign(4, G.P);
  for (int i = 0; i < 2; ++i) {
    Polynomial sRQ(G.Q.size() + 1, 0.0);  // R_i s Q
    for (std::size_t m = 0; m < G.Q.size(); ++m) sRQ[m + 1] = valve[i] * G.Q[m];
    h.num[static_cast<std::size_t>(3 * i)] = add(G.P, sRQ);
  }
  return h;
}

}  // namespace hisnet::runtime
