#pragma once
/// \file
/// Checks, evaluation and the polynomial split of a pipeline's port operator H(s) = s Z(s)
/// (runtime/vehicle/port_operator.h; docs/MODEL.md §3.7): H = M2 s^2 + M1 s + M0 + R(s) with
/// R = N(s)/den(s) strictly proper. M2 joins the mass matrix, M1 the damping, M0 the stiffness
/// (each through the pipeline's area map), R is realised with states
/// (runtime/vehicle/port_realisation.h).

#include <complex>
#include <string>
#include <string_view>

#include <Eigen/Dense>

#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/parameters.h"
#include "runtime/vehicle/port_operator.h"

namespace hisnet::runtime {

/// Largest deg den the state space realises (a pipeline of k ports adds at most k deg den
/// states before reduction, as few as the McMillan degree of its remainder after).
inline constexpr int kMaxPortOrder = kMaxBranchOrder;
/// A pipeline has at most one port per chamber of the half-car.
inline constexpr int kMaxPorts = 4;

/// "LeftUpper", "LeftLower", "RightUpper", "RightLower".
std::string_view chamber_name(Chamber c);

/// A pipeline's port matrix H = num/den without the chambers its ports connect: the part of a
/// PortOperator the checks, the evaluation and the split need, shared by the half-car's
/// pipelines and the full car's (runtime/vehicle/full_car_port_model.h). Views, not copies.
struct PortMatrixView {
  int ports = 0;
  const std::vector<double>& den;
  const std::vector<std::vector<double>>& num;
};
inline PortMatrixView view_of(const PortOperator& h) { return {h.ports(), h.den, h.num}; }

/// Throws ModelError, the message prefixed with label (e.g. "pipeline A"), unless: 1 to 4
/// ports, no chamber twice, num has ports^2 entries, every coefficient is finite, den is not
/// the zero polynomial (trailing exact zeros, e.g. an evaluator's zero padding, are ignored; the
/// last nonzero coefficient is den's leading one), deg den <= kMaxPortOrder, deg num_ij <=
/// deg den + 2 (a larger excess would differentiate acceleration) and num is symmetric within
/// rounding (|num_ij[m] - num_ji[m]| <= 1e-10 max(|num_ij[m]|, |num_ji[m]|) + 1e-13 times the
/// largest |num_..[m]|; Z = Z^T for a reciprocal network).
void validate_port_operator(const PortOperator& h, std::string_view label);
/// The same checks but the chambers' (validate_port_operator = distinct chambers + this).
void validate_port_matrix(const PortMatrixView& h, std::string_view label);

/// H(s) = num(s)/den(s), k x k, evaluated directly (no checks).
Eigen::MatrixXcd evaluate_port_operator(const PortOperator& h, std::complex<double> s);
Eigen::MatrixXcd evaluate_port_matrix(const PortMatrixView& h, std::complex<double> s);

/// H = M2 s^2 + M1 s + M0 + R(s), R = sum_j N_j s^j / den(s), deg R's numerator < deg den.
/// Every matrix is symmetric (num is symmetrised: (num_ij + num_ji)/2).
struct PortSplit {
  Eigen::MatrixXd M2, M1, M0;  ///< k x k
  /// k x (k n), n = deg den: block j (columns j k .. j k + k - 1) is N_j.
  Eigen::MatrixXd remainder;
  /// den without its trailing zeros: n + 1 coefficients, ascending powers, last nonzero.
  Eigen::VectorXd denominator;
  int ports() const { return static_cast<int>(M0.rows()); }
  int order() const { return static_cast<int>(denominator.size()) - 1; }
};

/// validate_port_operator, then the split by long division of each entry by den. Writes into
/// `out`, reusing its storage (no allocation when `out` already has the shape).
void split_port_operator(const PortOperator& h, std::string_view label, PortSplit& out);
PortSplit split_port_operator(const PortOperator& h, std::string_view label);
/// The same for a port matrix alone (validate_port_matrix, then the split).
void split_port_matrix(const PortMatrixView& h, std::string_view label, PortSplit& out);

/// R(s) of a split evaluated directly, k x k.
Eigen::MatrixXcd evaluate_port_remainder(const PortSplit& split, std::complex<double> s);

/// The benchmark-form pipeline (docs/MODEL.md §3.2–3.4) with branch operator G = P/Q:
/// pipeline 'A' has ports [LeftUpper, RightLower] and H_A = s diag(R_u, R_l) + G 1 1^T,
/// pipeline 'B' ports [LeftLower, RightUpper] and H_B = s diag(R_l, R_u) + G 1 1^T (the valves
/// R_u, R_l of the vehicle). den = Q, num_ij = P + [i == j] R_i s Q. Throws ModelError for an
/// invalid branch (validate_branch) and std::invalid_argument for a pipeline other than 'A', 'B'.
PortOperator port_operator_from_branch(const VehicleParameters& p, const BranchOperator& G,
                                       char pipeline);

}  // namespace hisnet::runtime
