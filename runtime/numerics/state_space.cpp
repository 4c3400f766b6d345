#include "runtime/numerics/state_space.h"

#include "runtime/numerics/balancing.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {
namespace {

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

void require_shape(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols,
                   const char* name) {
  if (m.rows() != rows || m.cols() != cols) {
    throw ModelError(std::string("state space: ") + name + " is " + shape(m) + ", expected " +
                     std::to_string(rows) + "x" + std::to_string(cols));
  }
  // x * 0 is 0 for finite x and NaN otherwise: one vectorised sum instead of a test per entry.
  if (!((m.array() * 0.0).sum() == 0.0)) {
    throw ModelError(std::string("state space: ") + name + " has non-finite entries");
  }
}

Eigen::Index find_name(const std::vector<std::string>& names, std::string_view name,
                       const char* kind) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Eigen::Index>(i);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw ModelError(std::string("state space has no ") + kind + " '" + std::string(name) +
                   "'; it has: " + list);
}

std::string format_complex(std::complex<double> z) {
  const std::string im = format_number(std::abs(z.imag()));
  return format_number(z.real()) + (z.imag() < 0 ? "-" : "+") + im + "i";
}

}  // namespace

void validate_state_space(const StateSpace& ss) {
  const Eigen::Index n = ss.A.rows(), m = ss.B.cols(), p = ss.C.rows();
  require_shape(ss.A, n, n, "A");
  require_shape(ss.B, n, m, "B");
  require_shape(ss.C, p, n, "C");
  require_shape(ss.D, p, m, "D");
  require_shape(ss.D1, p, m, "D1");
  if (static_cast<Eigen::Index>(ss.state_names.size()) != n ||
      static_cast<Eigen::Index>(ss.input_names.size()) != m ||
      static_cast<Eigen::Index>(ss.output_names.size()) != p) {
    throw ModelError("state space: name counts (" + std::to_string(ss.state_names.size()) + ", " +
                     std::to_string(ss.input_names.size()) + ", " +
                     std::to_string(ss.output_names.size()) + ") do not match " +
                     std::to_string(n) + " states, " + std::to_string(m) + " inputs, " +
                     std::to_string(p) + " outputs");
  }
}

Eigen::Index input_index(const StateSpace& ss, std::string_view name) {
  return find_name(ss.input_names, name, "input");
}

Eigen::Index output_index(const StateSpace& ss, std::string_view name) {
  return find_name(ss.output_names, name, "output");
}

Eigen::MatrixXcd frequency_response(const StateSpace& ss, std::complex<double> s) {
  const Eigen::Index n = ss.num_states();
  Eigen::MatrixXcd H = ss.D.cast<std::complex<double>>() + s * ss.D1.cast<std::complex<double>>();
  if (n == 0) return H;
  const Eigen::MatrixXcd resolvent =
      s * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<std::complex<double>>();
  const Eigen::MatrixXcd X = resolvent.partialPivLu().solve(ss.B.cast<std::complex<double>>());
  H += ss.C.cast<std::complex<double>>() * X;
  return H;
}

Eigen::VectorXcd poles(const StateSpace& ss) {
  if (ss.num_states() == 0) return Eigen::VectorXcd(0);
  // Balanced first: the same eigenvalues, computed far more accurately for stiff models.
  Eigen::EigenSolver<Eigen::MatrixXd> solver(balanced(ss.A), /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) throw ModelError("poles: eigenvalue iteration failed");
  std::vector<std::complex<double>> values(solver.eigenvalues().data(),
                                           solver.eigenvalues().data() + ss.num_states());
  std::sort(values.begin(), values.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return Eigen::Map<Eigen::VectorXcd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

bool is_stable(const StateSpace& ss, std::string* why) { return is_stable(poles(ss), why); }

Stability stability(const Eigen::VectorXcd& p, std::string* why) {
  if (p.size() == 0) return Stability::kStable;
  const std::complex<double> rightmost = p(p.size() - 1);  // sorted by real part
  if (rightmost.real() < -1e-12 * std::max(1.0, std::abs(rightmost))) return Stability::kStable;
  const std::string pole =
      why ? "pole " + format_complex(rightmost) + " (rightmost of " + std::to_string(p.size()) + ")"
          : std::string();
  if (rightmost.real() < 0.0) {
    // Left of the axis, but by less than the eigenvalues' own roundoff: undecidable in double.
    if (why != nullptr) {
      *why = pole + " has damping ratio " + format_number(-rightmost.real() / std::abs(rightmost)) +
             ", below the 1e-12 the eigenvalues resolve: marginally stable at best (a nearly "
             "lossless resonance), not asymptotically stable to working precision";
    }
    return Stability::kMarginal;
  }
  if (why != nullptr) *why = pole + " has Re >= 0: the model is not asymptotically stable";
  return Stability::kUnstable;
}

bool is_stable(const Eigen::VectorXcd& p, std::string* why) {
  return stability(p, why) == Stability::kStable;
}

}  // namespace hisnet::runtime
