#pragma once
/// \file
/// A continuous-time LTI model x' = A x + B u, y = C x + D u + D1 u'. The D1 term carries the
/// outputs' direct dependence on input rates (tyre damping, inertances); the state equation
/// itself never contains u' (removed by the substitution x' = x - E u).

#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace hisnet::runtime {

struct StateSpace {
  Eigen::MatrixXd A, B, C, D, D1;
  std::vector<std::string> state_names, input_names, output_names;

  Eigen::Index num_states() const { return A.rows(); }
  Eigen::Index num_inputs() const { return B.cols(); }
  Eigen::Index num_outputs() const { return C.rows(); }
};

/// Throws ModelError unless all shapes and name counts agree and every entry is finite.
void validate_state_space(const StateSpace& ss);

/// Index of a named input/output; throws ModelError listing the names when absent.
Eigen::Index input_index(const StateSpace& ss, std::string_view name);
Eigen::Index output_index(const StateSpace& ss, std::string_view name);

/// H(s) = C (sI - A)^-1 B + D + s D1  (num_outputs x num_inputs).
Eigen::MatrixXcd frequency_response(const StateSpace& ss, std::complex<double> s);

/// Eigenvalues of A, sorted by real part, then imaginary part (deterministic order).
Eigen::VectorXcd poles(const StateSpace& ss);

/// What the poles say (docs/MODEL.md §10, "Poles"): stable, every pole has
/// Re(p) < -1e-12 max(1, |p|); marginal, the rightmost pole is left of the axis but by less than
/// that (a damping ratio the eigenvalues cannot resolve in double: a nearly lossless resonance);
/// unstable, a pole has Re(p) >= 0.
enum class Stability { kStable, kMarginal, kUnstable };

/// The verdict on poles computed with poles() (sorted by real part). When it is not kStable and
/// why is given, *why names the rightmost pole and the reason, e.g. "pole 0.5+2i (rightmost of
/// 8) has Re >= 0: ...".
Stability stability(const Eigen::VectorXcd& sorted_poles, std::string* why = nullptr);

/// Asymptotic stability: stability() == kStable (marginal counts as not stable).
bool is_stable(const StateSpace& ss, std::string* why = nullptr);
/// The same test on poles already computed with poles() (sorted by real part): callers that
/// need the poles anyway do not pay for a second eigenvalue decomposition.
bool is_stable(const Eigen::VectorXcd& sorted_poles, std::string* why = nullptr);

}  // namespace hisnet::runtime
