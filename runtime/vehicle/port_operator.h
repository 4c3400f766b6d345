#pragma once
/// \file
/// The port operator of one HIS pipeline, the general form of the branch operator
/// (runtime/vehicle/branch_operator.h; issue 13, docs/MODEL.md §3.1–3.4): a pipeline is a
/// k-port hydraulic network whose ports are cylinder chambers; its port impedance matrix Z(s)
/// (pressure = Z · flow, flow positive out of the chamber into the network) acts on the port
/// flows Q = A_e v. With the strut displacements Delta (v = s Delta) the pipeline's pressures are
/// P = H(s) A_e Delta, H(s) = s Z(s), which stays finite at s = 0 when compliances to the
/// reference make Z ~ 1/s there. H is written over one common denominator:
///
///     H_ij(s) = num[i * ports + j](s) / den(s)      (ascending powers of s)
///
/// Z = Z^T (reciprocity), so num is symmetric. The branch-operator form is the special case
/// H = s diag(R_u, R_l) + G(s) 1 1^T (two valves into one node feeding the branch G).
///
/// The generated/compiled pipeline evaluators (codegen side) write this layout: inputs = the
/// whole model's parameter values (the placed netlist's parameter names in canonical order, the
/// same vector for every pipeline); outputs =
/// den[0..deg_den], then for every upper-triangular entry (i <= j, row-major order:
/// (0,0), (0,1), ..., (0,k-1), (1,1), ...) num_ij[0..deg_num], zero-padded.

#include <string>
#include <vector>

namespace hisnet::runtime {

/// A cylinder chamber of the half-car (docs/MODEL.md §3.1). Port flow out of the chamber is
/// -A_u v_L (LeftUpper), +A_l v_L (LeftLower), -A_u v_R (RightUpper), +A_l v_R (RightLower).
enum class Chamber { LeftUpper, LeftLower, RightUpper, RightLower };

/// H(s) = s Z(s) of one pipeline over a common denominator (see the file comment).
struct PortOperator {
  std::vector<Chamber> chambers;         ///< the chamber of each port, in port order (k ports)
  std::vector<double> den;               ///< common denominator, ascending powers of s
  std::vector<std::vector<double>> num;  ///< k*k numerators, row-major, symmetric
  int ports() const { return static_cast<int>(chambers.size()); }
};

/// The shape of a pipeline evaluator's outputs (see the file comment).
struct PortOperatorShape {
  int ports = 0;
  int deg_den = 0;
  int deg_num = 0;
  /// Number of outputs: (deg_den + 1) + ports (ports + 1) / 2 * (deg_num + 1).
  int output_count() const { return (deg_den + 1) + ports * (ports + 1) / 2 * (deg_num + 1); }
};

}  // namespace hisnet::runtime
