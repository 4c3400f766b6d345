#pragma once
/// \file
/// An independent Laplace-domain solve of the half-car coupled to a numeric hydraulic netlist
/// (docs/MODEL.md §1–§3), for checking the port-operator model (issue 13). It shares no code
/// with runtime/ except VehicleParameters (the values) and the Chamber enum (a name): the
/// geometry, the nodal equations and the mechanics are written out here again.
///
/// Unknowns at one complex s: q = [z_s, theta, z_uL, z_uR] and the node pressures V_1..V_N
/// (node 0 is the reference, pressure 0). Equations:
///   (M s^2 + T^T K_s T + K_t(s)) q + T^T F_h = B_r(s) z_r + e_theta M_x,  F_h,i = sum over the
///   ports at strut i of e_port V_node(port)   (e = -A_u for an upper, +A_l for a lower chamber)
///   Y(s) V = J,  J_node = sum over the ports at the node of e_port s Delta_i(port)
/// (Y: nodal admittance matrix, R: 1/R, I: 1/(I s), C: C s between the element's nodes).

#include <complex>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "runtime/vehicle/parameters.h"
#include "runtime/vehicle/port_operator.h"

namespace hisnet::testing {

enum class LaplaceKind { R, I, C };

struct LaplaceElement {
  LaplaceKind kind;
  int a;  ///< node (0 = reference)
  int b;
  double value;  ///< Pa s/m^3 (R), Pa s^2/m^3 (I), m^3/Pa (C)
};

/// A port: the chamber whose flow enters the network at `node` (pressure = node - reference).
struct LaplacePort {
  int node;
  runtime::Chamber chamber;
};

/// Any number of pipelines in one netlist (they share only the reference node 0).
struct LaplaceNetlist {
  std::vector<LaplaceElement> elements;
  std::vector<LaplacePort> ports;
  int node_count() const;  ///< largest node index (nodes 1..N are unknowns)
};

/// Z(s) of the netlist seen from its ports (ports x ports, pressure = Z flow), by nodal
/// analysis: Z = S^T Y^-1 S with S the port-node incidence.
Eigen::MatrixXcd laplace_port_impedance(const LaplaceNetlist& net, std::complex<double> s);

/// The 9 x 3 transfer matrix (outputs z_s, theta, zdd_s, Delta_L, Delta_R, F_L, F_R, F_tL,
/// F_tR; inputs z_rL, z_rR, M_x) of the half-car coupled to the netlist, from one equilibrated
/// dense LU solve of the (4 + N)-unknown system above. F_i = k_i Delta_i + F_h,i, F_t = (k_t +
/// c_t s)(z_r - z_u), zdd_s = s^2 z_s.
Eigen::MatrixXcd laplace_half_car_response(const runtime::VehicleParameters& p,
                                           const LaplaceNetlist& net, std::complex<double> s);

/// The benchmark HIS (docs/MODEL.md §3.2) as a netlist: pipeline A nodes 1 (LeftUpper), 2
/// (RightLower), 3 (valve node N_A), 4 (accumulator inlet); pipeline B nodes 5 (LeftLower),
/// 6 (RightUpper), 7, 8; R_u, R_l at the valves, R_a and C_A in series to the reference.
LaplaceNetlist laplace_benchmark_his(const runtime::VehicleParameters& p);

/// A random connected R/I/C network on nodes 0..nodes with `ports` ports at distinct nodes
/// 1..ports (chambers in enum order), element values log-uniform around typical HIS sizes.
LaplaceNetlist random_laplace_network(std::mt19937_64& rng, int nodes, int extra_elements,
                                      int ports);

}  // namespace hisnet::testing
