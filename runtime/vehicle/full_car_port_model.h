#pragma once
/// \file
/// The 7-DOF full car with its HIS given as pipelines of port operators H = s Z (docs/MODEL.md
/// §2.1, issue 17): the full-car form of runtime/vehicle/half_car_port_model.h. A pipeline may
/// link chambers at any of the four corners, so a cross-axle system (each pipeline a
/// five-terminal network: four chambers and the reference, Kinetic-H2-like) and two per-axle
/// half-car circuits are two sets of pipelines on one model.
///
/// Coordinates (every vertical one positive up): q = [z_s, theta, phi, z_uFL, z_uFR, z_uRL,
/// z_uRR], theta > 0 raises the LEFT side, phi > 0 raises the FRONT. The body corner above
/// corner i is z_s + y_i theta + x_i phi with y = +l (left), -l (right), x = +a (front), -b
/// (rear); strut compression Delta_i = z_u,i - (that), Delta = T q, T = [-D, I].

#include <array>
#include <complex>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/full_car_parameters.h"

namespace hisnet::runtime {

namespace full_car {
enum Corner : int { kFL = 0, kFR, kRL, kRR };
inline constexpr std::array<std::string_view, 4> kCornerNames = {"FL", "FR", "RL", "RR"};

enum Input : int { kZrFL = 0, kZrFR, kZrRL, kZrRR, kMx, kMy };
inline constexpr std::array<std::string_view, 6> kInputNames = {"z_rFL", "z_rFR", "z_rRL",
                                                                "z_rRR", "M_x",   "M_y"};

enum Output : int {
  kZs = 0,
  kTheta,
  kPhi,
  kZddS,
  kDeltaFL,
  kDeltaFR,
  kDeltaRL,
  kDeltaRR,
  kFFL,
  kFFR,
  kFRL,
  kFRR,
  kFtFL,
  kFtFR,
  kFtRL,
  kFtRR
};
inline constexpr std::array<std::string_view, 16> kOutputNames = {
    "z_s",  "theta", "phi",  "zdd_s", "Delta_FL", "Delta_FR", "Delta_RL", "Delta_RR",
    "F_FL", "F_FR",  "F_RL", "F_RR",  "F_tFL",    "F_tFR",    "F_tRL",    "F_tRR"};

inline constexpr std::array<std::string_view, 14> kMechanicalStateNames = {
    "z_s",   "theta",   "phi",   "z_uFL",   "z_uFR",   "z_uRL",   "z_uRR",
    "v_z_s", "v_theta", "v_phi", "v_z_uFL", "v_z_uFR", "v_z_uRL", "v_z_uRR"};
}  // namespace full_car

/// A cylinder chamber of the full car: the upper (annulus, rod side) or the lower (full bore)
/// chamber at a corner. Port flow out of it is -A_u v_i (upper) or +A_l v_i (lower).
struct CornerChamber {
  full_car::Corner corner = full_car::kFL;
  bool upper = true;
  bool operator==(const CornerChamber&) const = default;
};

/// "FL upper", "RR lower", ...
std::string chamber_name(const CornerChamber& c);

/// One pipeline: its port chambers and H(s) = num/den over a common denominator, laid out as
/// runtime::PortOperator (runtime/vehicle/port_operator.h).
struct FullCarPipeline {
  std::vector<CornerChamber> chambers;
  std::vector<double> den;
  std::vector<std::vector<double>> num;
  int ports() const { return static_cast<int>(chambers.size()); }
};

/// A pipeline whose chambers each feed one node through a valve, the node feeding the branch
/// G = P/Q to the reference (the benchmark form of docs/MODEL.md §3.4 with k ports):
/// H = s diag(R_1 .. R_k) + G 1 1^T, i.e. den = Q, num_ij = P + [i == j] R_i s Q. Throws
/// ModelError for an invalid branch or a valve count that differs from the chambers'.
FullCarPipeline star_pipeline(const std::vector<CornerChamber>& chambers,
                              const std::vector<double>& valves, const BranchOperator& G);

/// The cross-axle roll-resistant layout (docs/MODEL.md §3.8): pipeline A links the FL and RL
/// upper chambers with the FR and RR lower ones, pipeline B the mirror; each through its
/// valve (R_u at an upper chamber, R_l at a lower one) into one node with the branch G.
std::vector<FullCarPipeline> cross_axle_pipelines(double R_u, double R_l, const BranchOperator& G);
/// Two independent half-car circuits, one per axle (the paper's layout on each axle): front A
/// = [FL upper, FR lower], front B = [FL lower, FR upper], then the rear's, each with the
/// branch G.
std::vector<FullCarPipeline> per_axle_pipelines(double R_u, double R_l, const BranchOperator& G);

/// x' = A x + B u, y = C x + D u + D1 u' with u = full_car::kInputNames and y =
/// full_car::kOutputNames; states: the 14 mechanical states, then each pipeline's remainder
/// states (eta_A1.., eta_B1.., ...). Assembled as the half-car port model: each pipeline split
/// H = M2 s^2 + M1 s + M0 + R(s), the polynomial part through U = T^T A_e into the mass,
/// damping and stiffness, R realised minimally. Throws ParameterError for invalid parameters
/// and ModelError for an invalid pipeline (labelled "pipeline A", ...), a chamber that is the
/// port of no pipeline or of two, and a mass matrix that is not positive definite.
StateSpace full_car_port_state_space(const FullCarParameters& p,
                                     const std::vector<FullCarPipeline>& pipelines);

/// Direct Laplace-domain solve of the same model, independent of the realisation:
/// [M s^2 + T^T K_s T + K_t(s) + sum_X U_X H_X(s) U_X^T] q = B_r(s) z_r + e_theta M_x +
/// e_phi M_y, then the outputs as in the state space. 16 x 6. Same checks.
Eigen::MatrixXcd full_car_port_frequency_response(const FullCarParameters& p,
                                                  const std::vector<FullCarPipeline>& pipelines,
                                                  std::complex<double> s);

}  // namespace hisnet::runtime
