#pragma once
/// \file
/// The physical HIS (two-pipeline anti-roll topology, docs/MODEL.md §3) coupled to the 4-DOF
/// roll-plane half-car (docs/MODEL.md §2), as one ODE for CVODE. All variables are deviations from
/// the static equilibrium at the system pressure p_0 (docs/MODEL.md §9), so the initial state is 0.
///
/// Mechanics (docs/MODEL.md §2, HIS force in place of the linear F_h):
///   m_s z̈_s = F_L + F_R,  I_r θ̈ = l_L F_L − l_R F_R + M_x,
///   m_ui z̈_ui = −F_i + F_ti,  F_ti = max(−F_ti,static, k_ti (z_ri − z_ui) + c_ti (ż_ri − ż_ui))
///   (a unilateral tyre: no tension once the wheel leaves the road),
///   F_i = k_i Δ_i + A_l δp_il − A_u δp_iu,   Δ = T q (components/cylinder.h).
/// Hydraulics, per pipeline X ∈ {A, B} (A: left-upper ↔ right-lower, B: left-lower ↔
/// right-upper, docs/MODEL.md §3.1), chambers c = 1, 2:
///   chamber pressure  dδp_c/dt = (−Q_c − φ dV_c/dt) / (V_c(Δ) φ')  (oil with entrained air,
///                     φ(δp) its density ratio, components/fluid_volume.h)
///   leg flow          I_leg dQ_c/dt = δp_c − δp_N − Δp_valve(Q_c) − Δp_leg(Q_c)
///                     (damper valve at the cylinder port in series with the pipe leg;
///                      Δp_valve = orifice inverse law or R Q; Δp_leg = pipe friction)
///   node N            V_N φ' dδp_N/dt = Q_1 + Q_2 − Q_branch
///   accumulator       dV_L/dt = flow into port M, δp_M = p_acc(V_L) − p_0   (accumulator.h)
///   branch parts      between N and M in the network's topology (branch_design.h):
///                     orifice flow algebraic in its end pressures, pipe flow and device
///                     piston (x, u) as states, each internal junction a pressure state.
/// Fluid volume of each pipeline (reference volume, conserved exactly by these equations):
///   W_X = Σ_c V_c φ(δp_c) + Σ_nodes V φ(δp) + V_L.
/// Stored energy (non-increasing once the input stops, up to O(δp/β) from the linear density
/// and, with entrained air, the air's share of the p dV work at the moving chamber walls,
/// relative O(α p_atm/p)):
///   kinetic + springs + tyres + Σ V ∫x φ' dx + Σ ½ I Q² + devices + accumulator gas
///   (while the tyres keep contact).

#include <array>
#include <string>
#include <vector>

#include "physical/branch_design.h"
#include "physical/components/accumulator.h"
#include "physical/components/cylinder.h"
#include "physical/components/dual_spring_device.h"
#include "physical/components/fluid_volume.h"
#include "physical/components/orifice.h"
#include "physical/components/pipe.h"
#include "physical/excitation.h"
#include "physical/physical_parameters.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::physical {

/// Sampled outputs. The first nine match runtime's half-car outputs (same names and signs).
enum PhysicalOutput : int {
  kOutZs = 0,
  kOutTheta,
  kOutZddS,
  kOutDeltaL,
  kOutDeltaR,
  kOutFL,
  kOutFR,
  kOutFtL,
  kOutFtR,
  kOutQA1,  ///< leg flow out of the left-upper chamber (m^3/s)
  kOutQA2,  ///< leg flow out of the right-lower chamber
  kOutQB1,  ///< leg flow out of the left-lower chamber
  kOutQB2,  ///< leg flow out of the right-upper chamber
  kOutQbA,  ///< flow into the accumulator branch of pipeline A, N → M (m^3/s)
  kOutQbB,
  kOutPNA,  ///< absolute pressure at node N of pipeline A (Pa)
  kOutPNB,
  kNumOutputs
};
inline constexpr std::array<const char*, kNumOutputs> kPhysicalOutputNames{
    "z_s",  "theta", "zdd_s", "Delta_L", "Delta_R", "F_L",  "F_R",  "F_tL", "F_tR",
    "Q_A1", "Q_A2",  "Q_B1",  "Q_B2",    "Q_bA",    "Q_bB", "p_NA", "p_NB"};

/// Quantities checked against the parts' physical limits at every sample.
struct LimitSample {
  double device_travel_ratio = 0.0;  ///< max |x|/x_max over devices (0 without devices)
  int device_index = -1;             ///< which device (index into device_names())
  double min_liquid_volume = 0.0;    ///< min over pipelines of the accumulator liquid V_L (m^3)
  double min_pressure = 0.0;         ///< min absolute pressure anywhere (Pa)
  double stroke_ratio = 0.0;         ///< max |Δ_i| / (s/2)
  /// min over both tyres of static load + spring-damper force (N); <= 0 means the wheel has left
  /// the road (the model then applies no tyre force), its magnitude how hard the law would pull.
  double min_tyre_load = 0.0;
};

class PhysicalHisModel {
 public:
  /// Validates everything (ParameterError naming the parameter) and lays out the state.
  PhysicalHisModel(const runtime::VehicleParameters& vehicle, const PhysicalParameters& params,
                   const BranchDesign& branch);

  int size() const { return num_states_; }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<double>& nominal_magnitudes() const { return nominal_; }
  /// The static equilibrium (all deviations 0).
  std::vector<double> initial_state() const { return std::vector<double>(num_states_, 0.0); }

  /// y' = f(y, input); returns 0, or 1 (recoverable) when the state leaves the model's domain
  /// (gas volume exhausted, non-finite values).
  int derivatives(const double* y, const ExcitationSample& in, double* dy) const;
  /// kNumOutputs values at state y.
  void outputs(const double* y, const ExcitationSample& in, double* out) const;
  LimitSample limits(const double* y, const ExcitationSample& in) const;
  /// Stored energy relative to the static equilibrium (J).
  double energy(const double* y, const ExcitationSample& in) const;
  /// W_X of pipeline 0 (A) or 1 (B) (m^3).
  double fluid_volume(int pipeline, const double* y) const;

  const runtime::VehicleParameters& vehicle() const { return vehicle_; }
  const PhysicalParameters& parameters() const { return params_; }
  const BranchDesign& branch() const { return branch_; }
  const StaticLoads& loads() const { return loads_; }
  const Cylinder& cylinder() const { return cylinder_; }
  const GasAccumulator& accumulator() const { return accumulator_; }
  const Pipe& leg() const { return leg_; }
  const Orifice& upper_valve() const { return valve_u_; }
  const Orifice& lower_valve() const { return valve_l_; }
  /// Element names of the branch's devices / orifices / pipes, in limits() index order.
  const std::vector<std::string>& device_names() const { return device_names_; }
  const Orifice& branch_orifice(const std::string& element) const;
  const Pipe& branch_pipe(const std::string& element) const;
  const DualSpringDevice& branch_device(const std::string& element) const;
  /// V_N and each junction's volume (m^3): node 0 = N, node 1 = M (0: the gas governs),
  /// nodes 2.. junctions.
  const std::vector<double>& node_volumes() const { return node_volume_; }

 private:
  struct Edge {
    PartKind kind;
    int a, b;
    int part;   // index into orifices_/pipes_/devices_
    int state;  // offset of its states within the pipeline block (-1 for orifices)
  };
  struct Chamber {
    int side;  // 0 = left, 1 = right
    bool upper;
  };
  // Pressures (δp) of every node of pipeline X at state y.
  void node_pressures(int pipeline, const double* y, double* p) const;
  double edge_flow(const Edge& e, const double* block, const double* p) const;
  // Tyre force deviation of side 0 (left) / 1 (right): the spring-damper law, limited below by
  // the static load's negative (a tyre cannot pull, docs/MODEL.md §9.2).
  double tyre_force(int side, const double* y, const ExcitationSample& in) const;
  // The spring-damper law alone (may pull: its minimum measures lift-off).
  double tyre_spring_damper_force(int side, const double* y, const ExcitationSample& in) const;
  double valve_pressure_drop(bool upper, double Q) const;

  runtime::VehicleParameters vehicle_;
  PhysicalParameters params_;
  BranchDesign branch_;
  StaticLoads loads_;
  FluidVolumeLaw fluid_law_;
  Cylinder cylinder_;
  GasAccumulator accumulator_;
  Pipe leg_;
  Orifice valve_u_, valve_l_;
  std::vector<Orifice> orifices_;
  std::vector<Pipe> pipes_;
  std::vector<DualSpringDevice> devices_;
  std::vector<std::string> orifice_names_, pipe_names_, device_names_;
  BranchCircuit circuit_;
  std::vector<Edge> edges_;
  std::vector<double> node_volume_;
  std::array<std::array<Chamber, 2>, 2> chambers_;
  int block_size_ = 0;
  std::array<int, 2> block_{};
  int num_states_ = 0;
  std::vector<std::string> state_names_;
  std::vector<double> nominal_;
};

}  // namespace hisnet::physical
